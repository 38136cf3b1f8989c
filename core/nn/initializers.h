#pragma once
// Weight initializers drawing from core::Rng, matching PyTorch's formulas.

#include <Eigen/Core>

#include "core/base/rng.h"
#include "core/nn/layer.h"

namespace dojo::nn {

/// Writable view of a weight matrix (rows = fan_out, cols = fan_in) or a bias column.
using MatrixRef = Eigen::Ref<Eigen::MatrixXf>;

/// Fills `values` with U(−bound, bound), drawing column by column.
void initializeUniform(MatrixRef values, float bound, core::Rng& rng);
/// Fills `weights` with an orthogonal matrix times `gain` (as torch.nn.init.orthogonal_): the QR factor of a
/// Gaussian matrix with signs fixed by diag(R); rows are orthonormal when rows ≤ cols, else columns.
void initializeOrthogonal(MatrixRef weights, float gain, core::Rng& rng);
/// Initializes a fully connected layer: weights are fan_out × fan_in; `bias` may be empty. `gain` is used by
/// Orthogonal only (TorchDefault and XavierUniform follow PyTorch's defaults).
void initializeAffine(MatrixRef weights, MatrixRef bias, int fanIn, int fanOut, Init scheme, float gain,
                      core::Rng& rng);

}  // namespace dojo::nn
