// Weight initializers. Formulas follow PyTorch:
//   1. TorchDefault (nn.Linear.reset_parameters): kaiming_uniform_(a = √5) gives the bound 1/√fan_in for the
//      weights, and the bias is U(±1/√fan_in) too.
//   2. XavierUniform (xavier_uniform_, gain 1): bound √(6 / (fan_in + fan_out)); zero bias.
//   3. Orthogonal (orthogonal_): QR of a Gaussian matrix (transposed first when it has more columns than
//      rows), Q's columns multiplied by sign(diag(R)) so the result is uniformly distributed; zero bias.
// Random numbers come from core::Rng only, in column-major order, so equal seeds give equal networks.
#include "core/nn/initializers.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace dojo::nn {

void initializeUniform(MatrixRef values, float bound, core::Rng& rng) {
  for (Eigen::Index c = 0; c < values.cols(); ++c)
    for (Eigen::Index r = 0; r < values.rows(); ++r) values(r, c) = static_cast<float>(rng.uniform(-bound, bound));
}

void initializeOrthogonal(MatrixRef weights, float gain, core::Rng& rng) {
  const Eigen::Index rows = weights.rows();
  const Eigen::Index cols = weights.cols();
  if (rows == 0 || cols == 0) return;
  // Work on the tall orientation so Q has orthonormal columns.
  const bool transposed = rows < cols;
  const Eigen::Index tall = std::max(rows, cols);
  const Eigen::Index wide = std::min(rows, cols);
  Eigen::MatrixXd gaussian(tall, wide);
  for (Eigen::Index c = 0; c < wide; ++c)
    for (Eigen::Index r = 0; r < tall; ++r) gaussian(r, c) = rng.normal();

  // Thin Q of the Householder QR, with each column's sign taken from R's diagonal.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, wide);
  const Eigen::VectorXd diagonal = qr.matrixQR().diagonal();
  for (Eigen::Index c = 0; c < wide; ++c)
    if (diagonal(c) < 0) q.col(c) = -q.col(c);

  if (transposed)
    weights = (gain * q.transpose()).cast<float>();
  else
    weights = (gain * q).cast<float>();
}

void initializeAffine(MatrixRef weights, MatrixRef bias, int fanIn, int fanOut, Init scheme, float gain,
                      core::Rng& rng) {
  switch (scheme) {
    case Init::TorchDefault: {
      // Weights first, then biases, both U(±1/√fan_in).
      const float bound = fanIn > 0 ? 1.0f / std::sqrt(static_cast<float>(fanIn)) : 0.0f;
      initializeUniform(weights, bound, rng);
      initializeUniform(bias, bound, rng);
      return;
    }
    case Init::XavierUniform: {
      const float bound = std::sqrt(6.0f / static_cast<float>(std::max(1, fanIn + fanOut)));
      initializeUniform(weights, bound, rng);
      bias.setZero();
      return;
    }
    case Init::Orthogonal:
      initializeOrthogonal(weights, gain, rng);
      bias.setZero();
      return;
  }
}

}  // namespace dojo::nn
