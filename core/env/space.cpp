#include "core/env/space.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// Shortest text for a bound, with Gymnasium's spelling of infinities.
std::string formatBound(float value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
  return text;
}

// "(4,)" for one dimension, "(1, 64, 64)" for more, as Python prints a shape tuple.
std::string formatShape(const std::vector<int>& shape) {
  std::string out = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

// "[a b c ...]": the first few elements of a bound vector.
std::string formatVector(const Eigen::VectorXf& values) {
  constexpr Eigen::Index kShown = 8;
  std::string out = "[";
  for (Eigen::Index i = 0; i < std::min(values.size(), kShown); ++i) out += (i ? " " : "") + formatBound(values[i]);
  if (values.size() > kShown) out += " ...";
  return out + "]";
}

bool isIndex(float value, int count) {
  return value == std::floor(value) && value >= 0.0f && value < static_cast<float>(count);
}

}  // namespace

Space Space::box(const Eigen::VectorXf& low, const Eigen::VectorXf& high, std::vector<int> shape) {
  // Bounds must pair up, be ordered, and fill the shape exactly.
  if (low.size() != high.size())
    throw InputError({.key = "space"}, "Box bounds differ in length (" + std::to_string(low.size()) + " vs " +
                                           std::to_string(high.size()) + ")");
  if (shape.empty()) shape = {static_cast<int>(low.size())};
  long long elements = 1;
  for (int extent : shape) {
    if (extent <= 0) throw InputError({.key = "space"}, "Box shape extents must be positive");
    elements *= extent;
  }
  if (elements != low.size())
    throw InputError({.key = "space"},
                     "Box shape " + formatShape(shape) + " does not hold " + std::to_string(low.size()) + " elements");
  for (Eigen::Index i = 0; i < low.size(); ++i)
    if (std::isnan(low[i]) || std::isnan(high[i]) || low[i] > high[i])
      throw InputError({.key = "space"}, "Box bound " + std::to_string(i) + " is empty or NaN");
  Space space;
  space.kind = Kind::Box;
  space.low = low;
  space.high = high;
  space.shape = std::move(shape);
  return space;
}

Space Space::discrete(int n) {
  if (n < 1) throw InputError({.key = "space"}, "Discrete needs at least one choice, got " + std::to_string(n));
  Space space;
  space.kind = Kind::Discrete;
  space.nvec = {n};
  return space;
}

Space Space::multiDiscrete(std::vector<int> nvec) {
  if (nvec.empty()) throw InputError({.key = "space"}, "MultiDiscrete needs at least one branch");
  for (int n : nvec)
    if (n < 1) throw InputError({.key = "space"}, "MultiDiscrete branches need at least one choice");
  Space space;
  space.kind = Kind::MultiDiscrete;
  space.nvec = std::move(nvec);
  return space;
}

int Space::flatSize() const {
  switch (kind) {
    case Kind::Box:
      return static_cast<int>(low.size());
    case Kind::Discrete:
      return 1;
    case Kind::MultiDiscrete:
      return static_cast<int>(nvec.size());
  }
  return 0;
}

bool Space::contains(const Eigen::VectorXf& value) const {
  if (value.size() != flatSize()) return false;
  switch (kind) {
    case Kind::Box:
      // NaN fails both comparisons, so it is never contained.
      for (Eigen::Index i = 0; i < value.size(); ++i)
        if (!(value[i] >= low[i] && value[i] <= high[i])) return false;
      return true;
    case Kind::Discrete:
      return isIndex(value[0], nvec[0]);
    case Kind::MultiDiscrete:
      for (Eigen::Index i = 0; i < value.size(); ++i)
        if (!isIndex(value[i], nvec[static_cast<std::size_t>(i)])) return false;
      return true;
  }
  return false;
}

Eigen::VectorXf Space::sample(Rng& rng) const {
  Eigen::VectorXf value(flatSize());
  switch (kind) {
    case Kind::Box:
      // Per element, as Gymnasium: uniform when bounded, shifted exponential when bounded on one side,
      // standard normal when unbounded.
      for (Eigen::Index i = 0; i < value.size(); ++i) {
        const bool hasLow = std::isfinite(low[i]), hasHigh = std::isfinite(high[i]);
        double x;
        if (hasLow && hasHigh)
          x = rng.uniform(low[i], high[i]);
        else if (hasLow)
          x = low[i] - std::log1p(-rng.uniform());
        else if (hasHigh)
          x = high[i] + std::log1p(-rng.uniform());
        else
          x = rng.normal();
        // Rounding to float may step just past a bound; keep the sample inside.
        value[i] = std::clamp(static_cast<float>(x), low[i], high[i]);
      }
      break;
    case Kind::Discrete:
    case Kind::MultiDiscrete:
      for (Eigen::Index i = 0; i < value.size(); ++i)
        value[i] = static_cast<float>(rng.integer(static_cast<std::uint64_t>(nvec[static_cast<std::size_t>(i)])));
      break;
  }
  return value;
}

std::string Space::describe() const {
  switch (kind) {
    case Kind::Box: {
      // One pair of scalars when every element shares its bounds, else both vectors.
      std::string out = "Box" + formatShape(shape) + " ";
      const bool uniformBounds = low.size() > 0 && (low.array() == low[0]).all() && (high.array() == high[0]).all();
      if (uniformBounds) return out + "[" + formatBound(low[0]) + ", " + formatBound(high[0]) + "]";
      return out + "low=" + formatVector(low) + " high=" + formatVector(high);
    }
    case Kind::Discrete:
      return "Discrete(" + std::to_string(nvec[0]) + ")";
    case Kind::MultiDiscrete: {
      std::string out = "MultiDiscrete([";
      for (std::size_t i = 0; i < nvec.size(); ++i) out += (i ? " " : "") + std::to_string(nvec[i]);
      return out + "])";
    }
  }
  return {};
}

}  // namespace dojo::core
