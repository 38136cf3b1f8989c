#pragma once
// Typed observation and action spaces (Gymnasium's Box, Discrete and MultiDiscrete).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/rng.h"

namespace dojo::core {

/// A space of observations or actions. Every value travels as a flat float vector: a Box value
/// is its elements (row-major over `shape`, so an image is C×H×W), a Discrete value is one
/// element holding the index, a MultiDiscrete value holds one index per branch.
struct Space {
  enum class Kind { Box, Discrete, MultiDiscrete };

  Kind kind = Kind::Box;
  /// Box: element-wise bounds (±infinity allowed), length = product of shape.
  Eigen::VectorXf low, high;
  /// Box: the shape, e.g. {4} or {1, 64, 64} for a depth image.
  std::vector<int> shape;
  /// Discrete: {n}; MultiDiscrete: the number of choices of each branch.
  std::vector<int> nvec;

  /// A Box with the given bounds; `shape` defaults to {low.size()}.
  static Space box(const Eigen::VectorXf& low, const Eigen::VectorXf& high, std::vector<int> shape = {});
  /// A Discrete space with n choices {0..n-1}.
  static Space discrete(int n);
  /// A MultiDiscrete space with one branch per element of nvec.
  static Space multiDiscrete(std::vector<int> nvec);

  /// Length of the flat vector that carries one value.
  int flatSize() const;
  /// True when `value` has the right size, lies within bounds and (for discrete kinds) holds valid indices.
  bool contains(const Eigen::VectorXf& value) const;
  /// A uniformly random value (Box with infinite bounds samples a standard normal there, as Gymnasium does).
  Eigen::VectorXf sample(Rng& rng) const;
  /// For example "Box(4,) [-4.8, 4.8]", "Discrete(2)", "MultiDiscrete([3 3])".
  std::string describe() const;
};

}  // namespace dojo::core
