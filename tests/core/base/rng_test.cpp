// Rng: reproducible streams, exact state restore, sane distributions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/rng.h"

namespace dojo::core {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, StateRestoreContinuesExactlyIncludingSpareNormal) {
  Rng a(7);
  a.normal();  // leaves a spare normal pending
  const Rng::State saved = a.state();
  const double expected1 = a.normal(), expected2 = a.uniform();
  Rng b(0);
  b.setState(saved);
  EXPECT_EQ(b.normal(), expected1);
  EXPECT_EQ(b.uniform(), expected2);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng(1);
  const int n = 200000;
  double sumU = 0, sumN = 0, sumN2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sumU += u;
    const double z = rng.normal();
    sumN += z;
    sumN2 += z * z;
  }
  EXPECT_NEAR(sumU / n, 0.5, 0.005);
  EXPECT_NEAR(sumN / n, 0.0, 0.01);
  EXPECT_NEAR(sumN2 / n, 1.0, 0.02);  // about 6 standard errors
}

TEST(Rng, IntegerCoversRangeUniformly) {
  Rng rng(3);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) counts[rng.integer(5)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(Rng, SplitGivesIndependentStreams) {
  Rng parent(9);
  Rng child = parent.split();
  EXPECT_NE(child.next(), parent.next());
}

}  // namespace
}  // namespace dojo::core
