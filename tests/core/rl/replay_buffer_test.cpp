// ReplayBuffer: ring wraparound, uniform sampling of whole transitions, save/load.
#include <gtest/gtest.h>

#include "core/rl/common/replay_buffer.h"

namespace dojo::rl {
namespace {

// Transition k has obs (k, −k), action k/10, reward 100 + k, next obs (k + 0.5, 0), terminated for odd k.
void addTransition(ReplayBuffer& buffer, int k) {
  Eigen::Vector2f obs(static_cast<float>(k), static_cast<float>(-k));
  Eigen::VectorXf action = Eigen::VectorXf::Constant(1, k / 10.0f);
  Eigen::Vector2f next(k + 0.5f, 0.0f);
  buffer.add(obs, action, 100.0f + k, next, k % 2 == 1);
}

TEST(ReplayBuffer, RingOverwritesTheOldestTransition) {
  ReplayBuffer buffer(3, 2, 1);
  EXPECT_EQ(buffer.size(), 0);
  addTransition(buffer, 0);
  addTransition(buffer, 1);
  EXPECT_EQ(buffer.size(), 2);
  EXPECT_EQ(buffer.position(), 2);
  for (int k = 2; k < 5; ++k) addTransition(buffer, k);
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.position(), 2);
  // Slots now hold transitions 3, 4, 2; sample until each slot was seen and check it.
  core::Rng rng(1);
  ReplayBatch batch;
  buffer.sample(64, rng, batch);
  const int expected[] = {3, 4, 2};
  std::vector<int> seen(3, 0);
  for (int i = 0; i < 64; ++i) {
    const int slot = batch.indices[static_cast<std::size_t>(i)];
    ASSERT_GE(slot, 0);
    ASSERT_LT(slot, 3);
    const int k = expected[slot];
    ++seen[static_cast<std::size_t>(slot)];
    EXPECT_EQ(batch.observations(0, i), k);
    EXPECT_EQ(batch.observations(1, i), -k);
    EXPECT_FLOAT_EQ(batch.actions(0, i), k / 10.0f);
    EXPECT_EQ(batch.rewards[i], 100.0f + k);
    EXPECT_EQ(batch.nextObservations(0, i), k + 0.5f);
    EXPECT_EQ(batch.terminated[i], k % 2 == 1 ? 1.0f : 0.0f);
    EXPECT_EQ(batch.weights[i], 1.0f);
  }
  for (int count : seen) EXPECT_GT(count, 0);
}

TEST(ReplayBuffer, SamplesOnlyFilledSlotsUniformly) {
  ReplayBuffer buffer(100, 2, 1);
  for (int k = 0; k < 10; ++k) addTransition(buffer, k);
  core::Rng rng(2);
  ReplayBatch batch;
  std::vector<int> counts(10, 0);
  for (int round = 0; round < 1000; ++round) {
    buffer.sample(50, rng, batch);
    for (int slot : batch.indices) {
      ASSERT_LT(slot, 10);
      ++counts[static_cast<std::size_t>(slot)];
    }
  }
  for (int count : counts) EXPECT_NEAR(count / 50000.0, 0.1, 0.01);
}

TEST(ReplayBuffer, SaveLoadRoundTripsContentsAndPosition) {
  ReplayBuffer buffer(4, 2, 1);
  for (int k = 0; k < 6; ++k) addTransition(buffer, k);
  core::BinaryWriter out;
  buffer.save(out);
  ReplayBuffer copy(4, 2, 1);
  core::BinaryReader in(out.bytes(), "buffer");
  copy.load(in);
  EXPECT_TRUE(in.atEnd());
  EXPECT_EQ(copy.size(), 4);
  EXPECT_EQ(copy.position(), 2);
  core::Rng rngA(3), rngB(3);
  ReplayBatch a, b;
  buffer.sample(16, rngA, a);
  copy.sample(16, rngB, b);
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.nextObservations, b.nextObservations);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.terminated, b.terminated);
  // Another shape, or a truncated payload, is refused.
  ReplayBuffer other(5, 2, 1);
  core::BinaryReader again(out.bytes(), "buffer");
  EXPECT_THROW(other.load(again), core::InputError);
  core::BinaryReader truncated(out.bytes().substr(0, out.bytes().size() - 3), "buffer");
  ReplayBuffer fresh(4, 2, 1);
  EXPECT_THROW(fresh.load(truncated), core::InputError);
  EXPECT_EQ(fresh.size(), 0);
}

TEST(ReplayBuffer, LoadRefusesActionsThatAreNotValidIndices) {
  ReplayBuffer loose(4, 2, 1);
  for (int k = 0; k < 3; ++k) addTransition(loose, k * 10);  // actions 0, 1, 2
  core::BinaryWriter out;
  loose.save(out);
  ReplayBuffer twoChoices(4, 2, 1);
  twoChoices.requireActionIndices({2});
  core::BinaryReader in(out.bytes(), "buffer");
  EXPECT_THROW(twoChoices.load(in), core::InputError);
  ReplayBuffer threeChoices(4, 2, 1);
  threeChoices.requireActionIndices({3});
  core::BinaryReader again(out.bytes(), "buffer");
  threeChoices.load(again);
  EXPECT_EQ(threeChoices.size(), 3);
}

}  // namespace
}  // namespace dojo::rl

namespace dojo::rl {
namespace {

// A pixel space ([0, 255] everywhere) is stored as bytes; anything else (a normalized image, a plain
// Box) as floats.
TEST(ReplayBufferByteStorage, ChosenForPixelSpacesOnly) {
  const auto pixels = core::Space::box(Eigen::VectorXf::Zero(8), Eigen::VectorXf::Constant(8, 255.0f), {2, 2, 2});
  const auto normalized = core::Space::box(Eigen::VectorXf::Constant(8, -10.0f), Eigen::VectorXf::Constant(8, 10.0f));
  const auto depth = core::Space::box(Eigen::VectorXf::Zero(8), Eigen::VectorXf::Constant(8, 2.0f));
  EXPECT_EQ(observationStorageFor(pixels), ObservationStorage::Byte);
  EXPECT_EQ(observationStorageFor(normalized), ObservationStorage::Float32);
  EXPECT_EQ(observationStorageFor(depth), ObservationStorage::Float32);
  EXPECT_EQ(observationStorageFor(core::Space::discrete(4)), ObservationStorage::Float32);
}

// Byte storage gives back integer pixels exactly, rounds others to the nearest integer in 0..255,
// and survives a save/load round trip into a buffer with the same storage.
TEST(ReplayBufferByteStorage, StoresPixelsExactlyAndRoundTrips) {
  ReplayBuffer buffer(4, 3, 1, ObservationStorage::Byte);
  const Eigen::Vector3f obs(0.0f, 128.0f, 255.0f);
  const Eigen::Vector3f next(17.4f, -3.0f, 300.0f);
  buffer.add(obs, Eigen::VectorXf::Constant(1, 2.0f), 1.5f, next, true);
  core::Rng rng(3);
  ReplayBatch batch;
  buffer.sample(2, rng, batch);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(batch.observations.col(i), obs);
    EXPECT_EQ(batch.nextObservations.col(i), Eigen::Vector3f(17.0f, 0.0f, 255.0f));
    EXPECT_EQ(batch.rewards[i], 1.5f);
    EXPECT_EQ(batch.terminated[i], 1.0f);
  }
  core::BinaryWriter out;
  buffer.save(out);
  ReplayBuffer restored(4, 3, 1, ObservationStorage::Byte);
  core::BinaryReader in(out.bytes(), "buffer");
  restored.load(in);
  EXPECT_TRUE(in.atEnd());
  core::Rng rng2(3);
  ReplayBatch again;
  restored.sample(2, rng2, again);
  EXPECT_EQ(again.observations, batch.observations);
  EXPECT_EQ(again.nextObservations, batch.nextObservations);
  // The byte form is a quarter of the float form's observation bytes.
  ReplayBuffer floats(4, 3, 1);
  floats.add(obs, Eigen::VectorXf::Constant(1, 2.0f), 1.5f, next, true);
  core::BinaryWriter floatOut;
  floats.save(floatOut);
  EXPECT_EQ(floatOut.bytes().size() - out.bytes().size(), 2u * 3u * 3u);
}

}  // namespace
}  // namespace dojo::rl
