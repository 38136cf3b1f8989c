#include "widgets/plots/ema_smoother.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

namespace {
// The largest accepted weight; w = 1 would never move off the first value.
constexpr double kMaxWeight = 0.9999;
}  // namespace

void EmaSmoother::reset(double weight) {
  m_weight = std::isfinite(weight) ? std::clamp(weight, 0.0, kMaxWeight) : 0.0;
  m_biased = 0.0;
  m_weightPower = 1.0;
}

double EmaSmoother::push(double value) {
  // Gaps and infinities are shown as they are and leave the running average untouched.
  if (!std::isfinite(value)) return value;
  // Zero-started EMA, then divide by the total weight the inputs received so far (1 - w^n).
  m_biased = m_biased * m_weight + (1.0 - m_weight) * value;
  m_weightPower *= m_weight;
  return m_biased / (1.0 - m_weightPower);
}

std::vector<double> debiasedEma(std::span<const double> values, double weight) {
  EmaSmoother smoother(weight);
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values) out.push_back(smoother.push(v));
  return out;
}

}  // namespace dojo::widgets
