// PrioritizedReplayBuffer: priorities, sampling probabilities, importance weights against hand values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rl/common/prioritized_replay_buffer.h"

namespace dojo::rl {
namespace {

void fill(ReplayBuffer& buffer, int count) {
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXf obs = Eigen::VectorXf::Constant(1, static_cast<float>(k));
    buffer.add(obs, Eigen::VectorXf::Zero(1), 0.0f, obs, false);
  }
}

PrioritizedReplayOptions options(double alpha, double beta, double epsilon) {
  PrioritizedReplayOptions o;
  o.alpha = alpha;
  o.beta0 = beta;
  o.epsilon = epsilon;
  return o;
}

TEST(PrioritizedReplayBuffer, WeightsMatchHandComputedValues) {
  PrioritizedReplayBuffer buffer(4, 1, 1, options(0.5, 0.4, 0.5));
  fill(buffer, 4);
  // |δ| + ε = 1, 2, 4, 8, so p^α = 1, √2, 2, 2√2.
  buffer.updatePriorities({0, 1, 2, 3}, Eigen::Vector4f(0.5f, -1.5f, 3.5f, 7.5f));
  const double total = 1.0 + std::sqrt(2.0) + 2.0 + 2.0 * std::sqrt(2.0);
  const double probability[] = {1.0 / total, std::sqrt(2.0) / total, 2.0 / total, 2.0 * std::sqrt(2.0) / total};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(buffer.probability(i), probability[i], 1e-12);
  // w_i = (N·P(i))^−β / max_j (N·P(j))^−β.
  const double maxWeight = std::pow(4.0 * probability[0], -0.4);
  core::Rng rng(1);
  ReplayBatch batch;
  for (int round = 0; round < 20; ++round) {
    buffer.sample(8, rng, batch);
    for (int i = 0; i < 8; ++i) {
      const int slot = batch.indices[static_cast<std::size_t>(i)];
      EXPECT_NEAR(batch.weights[i], std::pow(4.0 * probability[slot], -0.4) / maxWeight, 1e-6);
      EXPECT_EQ(batch.observations(0, i), static_cast<float>(slot));
    }
  }
  // β = 1 gives w_i = P_min / P(i).
  buffer.setBeta(1.0);
  buffer.sample(8, rng, batch);
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(batch.weights[i], probability[0] / probability[batch.indices[static_cast<std::size_t>(i)]], 1e-6);
}

TEST(PrioritizedReplayBuffer, NewTransitionsGetTheMaximumPriority) {
  PrioritizedReplayBuffer buffer(8, 1, 1, options(1.0, 0.4, 0.0));
  fill(buffer, 2);
  EXPECT_DOUBLE_EQ(buffer.probability(0), 0.5);  // both start at priority 1
  buffer.updatePriorities({0, 1}, Eigen::Vector2f(3.0f, 1.0f));
  fill(buffer, 1);  // slot 2 gets max priority 3
  EXPECT_NEAR(buffer.probability(2), 3.0 / 7.0, 1e-12);
  EXPECT_NEAR(buffer.probability(1), 1.0 / 7.0, 1e-12);
}

TEST(PrioritizedReplayBuffer, SamplingFrequenciesFollowPriorities) {
  PrioritizedReplayBuffer buffer(5, 1, 1, options(1.0, 0.4, 0.0));
  fill(buffer, 5);
  buffer.updatePriorities({0, 1, 2, 3, 4}, (Eigen::VectorXf(5) << 1, 2, 3, 4, 0.5).finished());
  core::Rng rng(7);
  ReplayBatch batch;
  std::vector<int> counts(5, 0);
  const int rounds = 4000, batchSize = 32;
  for (int r = 0; r < rounds; ++r) {
    buffer.sample(batchSize, rng, batch);
    for (int slot : batch.indices) ++counts[static_cast<std::size_t>(slot)];
  }
  const double priorities[] = {1, 2, 3, 4, 0.5};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(counts[static_cast<std::size_t>(i)] / double(rounds * batchSize), priorities[i] / 10.5, 0.01) << i;
}

TEST(PrioritizedReplayBuffer, StratifiedSamplingCoversEqualPriorities) {
  // With equal priorities and batch = size, each segment holds exactly one slot.
  PrioritizedReplayBuffer buffer(4, 1, 1, options(0.6, 0.4, 1e-6));
  fill(buffer, 4);
  core::Rng rng(3);
  ReplayBatch batch;
  buffer.sample(4, rng, batch);
  EXPECT_EQ(batch.indices, (std::vector<int>{0, 1, 2, 3}));
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(batch.weights[i], 1.0f);
}

TEST(PrioritizedReplayBuffer, SaveLoadKeepsPriorities) {
  PrioritizedReplayBuffer buffer(4, 1, 1, options(0.7, 0.5, 1e-3));
  fill(buffer, 3);
  buffer.updatePriorities({0, 2}, Eigen::Vector2f(0.2f, 5.0f));
  buffer.setBeta(0.8);
  core::BinaryWriter out;
  buffer.save(out);
  PrioritizedReplayBuffer copy(4, 1, 1, options(0.7, 0.5, 1e-3));
  core::BinaryReader in(out.bytes(), "per");
  copy.load(in);
  EXPECT_TRUE(in.atEnd());
  EXPECT_DOUBLE_EQ(copy.beta(), 0.8);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(copy.probability(i), buffer.probability(i));
  fill(copy, 1);
  fill(buffer, 1);
  EXPECT_DOUBLE_EQ(copy.probability(3), buffer.probability(3));
}

}  // namespace
}  // namespace dojo::rl
