#pragma once
// Losses: value and gradient with respect to the prediction, averaged over all elements.

#include "core/nn/layer.h"

namespace dojo::nn {

/// Mean squared error ½-free (as PyTorch's MSELoss): mean((pred − target)²); writes d loss / d pred.
float mseLoss(const Matrix& prediction, const Matrix& target, Matrix& gradient);
/// Huber / smooth-L1 with threshold delta (PyTorch's SmoothL1Loss with beta = delta, as SB3's DQN).
float huberLoss(const Matrix& prediction, const Matrix& target, Matrix& gradient, float delta = 1.0f);
/// Per-sample weighted variants (importance weights of prioritized replay; one weight per column).
float weightedMseLoss(const Matrix& prediction, const Matrix& target, const Vector& weights, Matrix& gradient);
float weightedHuberLoss(const Matrix& prediction, const Matrix& target, const Vector& weights, Matrix& gradient,
                        float delta = 1.0f);

}  // namespace dojo::nn
