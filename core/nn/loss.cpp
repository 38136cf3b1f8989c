// Regression losses with PyTorch's "mean" reduction over every element.
//   1. MSE: mean (p − y)²; gradient 2(p − y)/N.
//   2. Smooth L1 with β = delta (SmoothL1Loss, as SB3's DQN uses F.smooth_l1_loss): ½d²/β where |d| < β,
//      else |d| − ½β; gradient d/β or sign(d), divided by N. β = 0 is the plain L1 loss, as in PyTorch.
//   3. Weighted variants multiply each column's element losses (and gradients) by that column's weight
//      before the mean over all elements (prioritized replay's importance weights).
//   4. Sums run in double; gradients are written into the caller's matrix, resized only on shape change.
#include "core/nn/loss.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dojo::nn {
namespace {

void checkShapes(const Matrix& prediction, const Matrix& target, const Vector* weights, const char* name) {
  if (prediction.rows() != target.rows() || prediction.cols() != target.cols())
    throw std::invalid_argument(std::string(name) + ": prediction is " + std::to_string(prediction.rows()) + "×" +
                                std::to_string(prediction.cols()) + " but target is " + std::to_string(target.rows()) +
                                "×" + std::to_string(target.cols()));
  if (weights && weights->size() != prediction.cols())
    throw std::invalid_argument(std::string(name) + ": expected one weight per column (" +
                                std::to_string(prediction.cols()) + "), got " + std::to_string(weights->size()));
}

// Squared error summed over the matrix (each column scaled by its weight); gradient 2·w·d/N.
float squaredError(const Matrix& prediction, const Matrix& target, const Vector* weights, Matrix& gradient) {
  const Eigen::Index count = prediction.size();
  gradient.resize(prediction.rows(), prediction.cols());
  if (count == 0) return 0.0f;
  const float scale = 2.0f / static_cast<float>(count);
  double sum = 0.0;
  for (Eigen::Index c = 0; c < prediction.cols(); ++c) {
    const float w = weights ? (*weights)(c) : 1.0f;
    gradient.col(c) = prediction.col(c) - target.col(c);
    sum += static_cast<double>(w) * static_cast<double>(gradient.col(c).squaredNorm());
    gradient.col(c) *= scale * w;
  }
  return static_cast<float>(sum / static_cast<double>(count));
}

// Smooth L1 summed over the matrix (each column scaled by its weight); gradient w·∂ℓ/∂p / N.
float smoothL1(const Matrix& prediction, const Matrix& target, const Vector* weights, Matrix& gradient, float beta) {
  const Eigen::Index count = prediction.size();
  gradient.resize(prediction.rows(), prediction.cols());
  if (count == 0) return 0.0f;
  const float inverseCount = 1.0f / static_cast<float>(count);
  double sum = 0.0;
  for (Eigen::Index c = 0; c < prediction.cols(); ++c) {
    const float w = weights ? (*weights)(c) : 1.0f;
    double columnSum = 0.0;
    for (Eigen::Index r = 0; r < prediction.rows(); ++r) {
      const float d = prediction(r, c) - target(r, c);
      const float magnitude = std::abs(d);
      float loss, slope;
      if (magnitude < beta) {
        // Quadratic zone.
        loss = 0.5f * d * d / beta;
        slope = d / beta;
      } else {
        // Linear zone.
        loss = magnitude - 0.5f * beta;
        slope = d > 0.0f ? 1.0f : (d < 0.0f ? -1.0f : 0.0f);
      }
      columnSum += loss;
      gradient(r, c) = w * slope * inverseCount;
    }
    sum += static_cast<double>(w) * columnSum;
  }
  return static_cast<float>(sum / static_cast<double>(count));
}

}  // namespace

float mseLoss(const Matrix& prediction, const Matrix& target, Matrix& gradient) {
  checkShapes(prediction, target, nullptr, "mseLoss");
  return squaredError(prediction, target, nullptr, gradient);
}

float huberLoss(const Matrix& prediction, const Matrix& target, Matrix& gradient, float delta) {
  checkShapes(prediction, target, nullptr, "huberLoss");
  if (!(delta >= 0.0f)) throw std::invalid_argument("huberLoss: delta must be non-negative");
  return smoothL1(prediction, target, nullptr, gradient, delta);
}

float weightedMseLoss(const Matrix& prediction, const Matrix& target, const Vector& weights, Matrix& gradient) {
  checkShapes(prediction, target, &weights, "weightedMseLoss");
  return squaredError(prediction, target, &weights, gradient);
}

float weightedHuberLoss(const Matrix& prediction, const Matrix& target, const Vector& weights, Matrix& gradient,
                        float delta) {
  checkShapes(prediction, target, &weights, "weightedHuberLoss");
  if (!(delta >= 0.0f)) throw std::invalid_argument("weightedHuberLoss: delta must be non-negative");
  return smoothL1(prediction, target, &weights, gradient, delta);
}

}  // namespace dojo::nn
