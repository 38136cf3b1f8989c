// VecNormalize on an image observation as the gripper spec uses it (depth plus a width channel that is 0
// except pixel [0, 0]): the {C, H, W} shape survives for the CNN, every pixel has its own statistics,
// constant pixels come out 0, and the clip holds.
#include <gtest/gtest.h>

#include <memory>

#include "core/env/vec_env.h"
#include "core/env/vec_normalize.h"

namespace dojo::core {
namespace {

// A {2, 8, 8} observation: channel 0 random depth in [0.3, 0.5] m, channel 1 zero but pixel [0, 0] = w/0.1.
class DepthWidthEnv final : public Env {
 public:
  static constexpr int kSide = 8, kSize = 2 * kSide * kSide;
  DepthWidthEnv() {
    m_observation =
        Space::box(Eigen::VectorXf::Zero(kSize), Eigen::VectorXf::Constant(kSize, 10.0f), {2, kSide, kSide});
    m_action = Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Ones(1));
  }
  const Space& observationSpace() const override { return m_observation; }
  const Space& actionSpace() const override { return m_action; }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_terms; }
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override {
    if (seed) m_rng.reseed(*seed);
    fill(observation);
  }
  void step(const Eigen::VectorXf&, StepResult& out) override {
    fill(out.observation);
    out.reward = static_cast<float>(m_rng.uniform());
    out.terminated = out.truncated = false;
  }
  std::string snapshot() const override { return {}; }
  void restore(const std::string&) override {}

 private:
  void fill(Eigen::VectorXf& observation) {
    observation.setZero(kSize);
    for (int i = 0; i < kSide * kSide; ++i) observation[i] = static_cast<float>(m_rng.uniform(0.3, 0.5));
    observation[kSide * kSide] = static_cast<float>(m_rng.uniform(0.0, 0.08)) / 0.1f;
  }
  Space m_observation, m_action;
  std::vector<RewardTermSpec> m_terms;
  Rng m_rng{1};
};

TEST(VecNormalizeImage, NormalizesEveryPixelAndKeepsTheImageShape) {
  std::vector<std::unique_ptr<Env>> envs;
  for (int i = 0; i < 2; ++i) envs.push_back(std::make_unique<DepthWidthEnv>());
  NormalizeOptions options{.observation = true, .reward = true, .clipObs = 10.0, .clipReward = 10.0, .gamma = 0.99};
  VecNormalize env(std::make_unique<VecEnv>(std::move(envs)), options);
  EXPECT_EQ(env.behaviour(0).observationSpace.shape, (std::vector<int>{2, 8, 8}));
  env.reset(3);
  for (int step = 0; step < 200; ++step) env.step();
  const Eigen::MatrixXf& obs = env.batch(0).observations;
  const int plane = DepthWidthEnv::kSide * DepthWidthEnv::kSide;
  // Depth pixels and the width pixel are standardized (|z| well inside the clip), the rest of the
  // width channel is constant and becomes 0.
  EXPECT_LT(obs.topRows(plane).cwiseAbs().maxCoeff(), 3.0f);
  EXPECT_GT(obs.topRows(plane).cwiseAbs().maxCoeff(), 0.1f);
  EXPECT_GT(std::abs(obs(plane, 0)) + std::abs(obs(plane, 1)), 0.0f);
  EXPECT_EQ(obs.bottomRows(plane - 1).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_LE(obs.cwiseAbs().maxCoeff(), 10.0f);
}

}  // namespace
}  // namespace dojo::core
