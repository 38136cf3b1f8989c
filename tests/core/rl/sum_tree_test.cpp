// SumTree: sums and minimum after writes, prefix-sum search, sampling proportions, save/load.
#include <gtest/gtest.h>

#include <limits>

#include "core/base/rng.h"
#include "core/rl/common/sum_tree.h"

namespace dojo::rl {
namespace {

TEST(SumTree, TotalAndMinimumFollowWrites) {
  SumTree tree(5);  // not a power of two
  EXPECT_EQ(tree.total(), 0.0);
  EXPECT_EQ(tree.minPositive(), std::numeric_limits<double>::infinity());
  const double values[] = {0.5, 2.0, 1.25, 4.0, 3.0};
  for (int i = 0; i < 5; ++i) tree.set(i, values[i]);
  EXPECT_DOUBLE_EQ(tree.total(), 10.75);
  EXPECT_DOUBLE_EQ(tree.minPositive(), 0.5);
  tree.set(0, 6.0);
  EXPECT_DOUBLE_EQ(tree.total(), 16.25);
  EXPECT_DOUBLE_EQ(tree.minPositive(), 1.25);
  tree.set(2, 0.0);  // an emptied leaf no longer counts for the minimum
  EXPECT_DOUBLE_EQ(tree.total(), 15.0);
  EXPECT_DOUBLE_EQ(tree.minPositive(), 2.0);
  EXPECT_DOUBLE_EQ(tree.get(3), 4.0);
}

TEST(SumTree, FindReturnsTheLeafHoldingTheMass) {
  SumTree tree(4);
  tree.set(0, 1.0);
  tree.set(1, 0.0);
  tree.set(2, 3.0);
  tree.set(3, 2.0);
  EXPECT_EQ(tree.find(0.0), 0);
  EXPECT_EQ(tree.find(0.999), 0);
  EXPECT_EQ(tree.find(1.0), 2);  // the empty leaf 1 is skipped
  EXPECT_EQ(tree.find(3.999), 2);
  EXPECT_EQ(tree.find(4.0), 3);
  EXPECT_EQ(tree.find(5.999), 3);
  EXPECT_EQ(tree.find(6.0), 3);  // at the total: the last positive leaf
  EXPECT_EQ(tree.find(7.5), 3);  // beyond it, too
}

TEST(SumTree, FindNeverReturnsAnEmptyTrailingLeaf) {
  SumTree tree(6);
  tree.set(0, 1.0);
  tree.set(1, 1.0);
  tree.set(2, 1.0);  // leaves 3..5 stay empty
  EXPECT_EQ(tree.find(3.0), 2);
  EXPECT_EQ(tree.find(2.9999999), 2);
}

TEST(SumTree, UniformMassesSampleLeavesInProportion) {
  SumTree tree(7);
  const double values[] = {1.0, 2.0, 0.0, 4.0, 0.5, 0.5, 2.0};
  for (int i = 0; i < 7; ++i) tree.set(i, values[i]);
  core::Rng rng(5);
  std::vector<int> counts(7, 0);
  const int draws = 200000;
  for (int k = 0; k < draws; ++k) ++counts[static_cast<std::size_t>(tree.find(rng.uniform() * tree.total()))];
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(counts[static_cast<std::size_t>(i)] / static_cast<double>(draws), values[i] / 10.0, 0.005) << i;
  EXPECT_EQ(counts[2], 0);
}

TEST(SumTree, SaveLoadRestoresLeavesAndSums) {
  SumTree tree(3);
  tree.set(0, 1.5);
  tree.set(2, 2.5);
  core::BinaryWriter out;
  tree.save(out);
  SumTree copy(3);
  core::BinaryReader in(out.bytes(), "tree");
  copy.load(in);
  EXPECT_DOUBLE_EQ(copy.total(), 4.0);
  EXPECT_DOUBLE_EQ(copy.minPositive(), 1.5);
  EXPECT_EQ(copy.find(1.6), 2);
  SumTree wrong(4);
  core::BinaryReader again(out.bytes(), "tree");
  EXPECT_THROW(wrong.load(again), core::InputError);
}

}  // namespace
}  // namespace dojo::rl
