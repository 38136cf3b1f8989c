#pragma once
// Tiny image environments for the CNN extractors: one-step tasks whose answer is where a bright pixel is.

#include <Eigen/Core>

#include "core/base/rng.h"
#include "core/env/space.h"
#include "tests/core/rl/offpolicy_test_envs.h"

namespace dojo::rl::offpolicy_testing {

/// A {2, 8, 8} image: channel 0 is dark but for one bright pixel at a random place, channel 1 is zero
/// but for pixel [0, 0], a random flip bit (an "extra feature"). Action 1 pays 1 when the pixel is in
/// the right half xor the flip bit is set, action 0 pays 1 otherwise. Optimal return 1, random 0.5.
struct BrightPixelEnv {
  static constexpr int kSide = 8;
  int column = 0;
  bool flip = false;

  core::Space observationSpace() const {
    const int size = 2 * kSide * kSide;
    return core::Space::box(Eigen::VectorXf::Zero(size), Eigen::VectorXf::Ones(size), {2, kSide, kSide});
  }
  core::Space actionSpace() const { return core::Space::discrete(2); }
  void reset(core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    obs.setZero();
    column = static_cast<int>(rng.integer(kSide));
    const int row = static_cast<int>(rng.integer(kSide));
    flip = rng.uniform() < 0.5;
    obs[row * kSide + column] = 1.0f;
    obs[kSide * kSide] = flip ? 1.0f : 0.0f;
  }
  int bestAction() const { return (column >= kSide / 2) != flip ? 1 : 0; }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng&, Eigen::Ref<Eigen::VectorXf>) {
    TinyStep out;
    out.reward = static_cast<int>(action[0]) == bestAction() ? 1.0f : 0.0f;
    out.terminated = true;
    return out;
  }
};

/// A {1, 8, 8} image with one bright pixel; act a ∈ [−1, 1], get −(a − x)² where x = (column − 3.5)/3.5.
/// Optimal return 0; a constant action scores about −0.43.
struct PixelTargetEnv {
  static constexpr int kSide = 8;
  float target = 0.0f;

  core::Space observationSpace() const {
    const int size = kSide * kSide;
    return core::Space::box(Eigen::VectorXf::Zero(size), Eigen::VectorXf::Ones(size), {1, kSide, kSide});
  }
  core::Space actionSpace() const {
    return core::Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Ones(1));
  }
  void reset(core::Rng& rng, Eigen::Ref<Eigen::VectorXf> obs) {
    obs.setZero();
    const int column = static_cast<int>(rng.integer(kSide));
    obs[static_cast<int>(rng.integer(kSide)) * kSide + column] = 1.0f;
    target = (static_cast<float>(column) - 3.5f) / 3.5f;
  }
  TinyStep step(const Eigen::Ref<const Eigen::VectorXf>& action, core::Rng&, Eigen::Ref<Eigen::VectorXf>) {
    const float error = action[0] - target;
    TinyStep out;
    out.reward = -error * error;
    out.terminated = true;
    return out;
  }
};

}  // namespace dojo::rl::offpolicy_testing
