// GAE(λ) advantages and returns against values computed by hand.
#include <gtest/gtest.h>

#include "core/rl/common/gae.h"

namespace dojo::rl {
namespace {

struct GaeCase {
  Eigen::MatrixXf rewards{1, 3}, values{1, 3}, starts{1, 3};
  Eigen::VectorXf lastValues = Eigen::VectorXf::Constant(1, 2.0f);
  Eigen::VectorXf lastDones = Eigen::VectorXf::Zero(1);
  Eigen::MatrixXf advantages, returns;
  GaeCase() {
    rewards << 1, 2, 3;
    values << 0.5f, 1.0f, 1.5f;
    starts << 1, 0, 0;
  }
  void run(float gamma, float lambda) {
    computeGae(rewards, values, starts, lastValues, lastDones, gamma, lambda, advantages, returns);
  }
};

TEST(Gae, MatchesHandComputedRecursion) {
  GaeCase c;
  c.run(0.9f, 0.8f);
  // δ = (1.4, 2.35, 3.3); A_t = δ_t + 0.72 A_{t+1}.
  EXPECT_NEAR(c.advantages(0, 2), 3.3f, 1e-5f);
  EXPECT_NEAR(c.advantages(0, 1), 4.726f, 1e-5f);
  EXPECT_NEAR(c.advantages(0, 0), 4.80272f, 1e-5f);
  EXPECT_NEAR(c.returns(0, 0), 5.30272f, 1e-5f);
  EXPECT_NEAR(c.returns(0, 1), 5.726f, 1e-5f);
  EXPECT_NEAR(c.returns(0, 2), 4.8f, 1e-5f);
}

TEST(Gae, EpisodeStartCutsBootstrapAndPropagation) {
  GaeCase c;
  c.starts(0, 2) = 1.0f;
  c.run(0.9f, 0.8f);
  EXPECT_NEAR(c.advantages(0, 2), 3.3f, 1e-5f);
  EXPECT_NEAR(c.advantages(0, 1), 1.0f, 1e-5f);  // r − V, nothing from the next episode
  EXPECT_NEAR(c.advantages(0, 0), 1.4f + 0.72f * 1.0f, 1e-5f);
}

TEST(Gae, LastDoneDropsLastValue) {
  GaeCase c;
  c.lastDones(0) = 1.0f;
  c.run(0.9f, 0.8f);
  EXPECT_NEAR(c.advantages(0, 2), 1.5f, 1e-5f);
  EXPECT_NEAR(c.advantages(0, 1), 3.43f, 1e-5f);
  EXPECT_NEAR(c.advantages(0, 0), 3.8696f, 1e-5f);
}

TEST(Gae, LambdaOneGivesDiscountedReturnsAndZeroGivesTdError) {
  GaeCase c;
  c.run(0.9f, 1.0f);
  EXPECT_NEAR(c.returns(0, 2), 4.8f, 1e-5f);
  EXPECT_NEAR(c.returns(0, 1), 6.32f, 1e-5f);
  EXPECT_NEAR(c.returns(0, 0), 6.688f, 1e-5f);
  c.run(0.9f, 0.0f);
  EXPECT_NEAR(c.advantages(0, 0), 1.4f, 1e-5f);
  EXPECT_NEAR(c.advantages(0, 1), 2.35f, 1e-5f);
  EXPECT_NEAR(c.returns(0, 1), 2.0f + 0.9f * 1.5f, 1e-5f);
}

TEST(Gae, AgentsAreIndependent) {
  GaeCase single;
  single.run(0.9f, 0.8f);
  // Agent 0 as before, agent 1 with other data and a done at the end.
  Eigen::MatrixXf rewards(2, 3), values(2, 3), starts(2, 3), advantages, returns;
  rewards << 1, 2, 3, -1, 0, 5;
  values << 0.5f, 1.0f, 1.5f, 0.0f, 0.0f, 0.0f;
  starts << 1, 0, 0, 0, 0, 0;
  const Eigen::VectorXf lastValues = Eigen::Vector2f(2.0f, 100.0f);
  const Eigen::VectorXf lastDones = Eigen::Vector2f(0.0f, 1.0f);
  computeGae(rewards, values, starts, lastValues, lastDones, 0.9f, 0.8f, advantages, returns);
  EXPECT_TRUE(advantages.row(0).isApprox(single.advantages.row(0)));
  // Agent 1: V = 0, so A_t = r_t + 0.72 A_{t+1}, with nothing after the done.
  EXPECT_NEAR(advantages(1, 2), 5.0f, 1e-5f);
  EXPECT_NEAR(advantages(1, 1), 0.72f * 5.0f, 1e-5f);
  EXPECT_NEAR(advantages(1, 0), -1.0f + 0.72f * 3.6f, 1e-5f);
}

}  // namespace
}  // namespace dojo::rl
