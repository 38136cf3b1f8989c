#pragma once

#include <span>
#include <vector>

namespace dojo::widgets {

/// TensorBoard's debiased exponential moving average, fed one value at a time.
///
/// After n finite values the output is (Σ_k (1-w)·w^(n-k)·y_k) / (1 - w^n), so the first outputs
/// are not pulled toward zero. Non-finite inputs pass through unchanged and do not enter the average.
class EmaSmoother {
 public:
  /// Creates a smoother with weight w in [0, 1) (0 = no smoothing); values outside are clamped.
  explicit EmaSmoother(double weight = 0.0) { reset(weight); }

  /// Forgets all inputs and sets a new weight in [0, 1).
  void reset(double weight);
  /// Adds one value and returns the smoothed value at that point.
  double push(double value);
  /// The weight in use, in [0, 1).
  double weight() const { return m_weight; }

 private:
  double m_weight = 0.0;
  double m_biased = 0.0;       // Σ (1-w)·w^(n-k)·y_k, the EMA started from zero.
  double m_weightPower = 1.0;  // w^n after n finite inputs.
};

/// Smooths a whole sequence with a fresh EmaSmoother of weight w and returns one output per input.
std::vector<double> debiasedEma(std::span<const double> values, double weight);

}  // namespace dojo::widgets
