// Space: sizes, membership, sampling and descriptions of Box, Discrete and MultiDiscrete.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/base/input_error.h"
#include "core/env/space.h"

namespace dojo::core {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Space cartPoleLikeBox() {
  Eigen::VectorXf high(4);
  high << 4.8f, kInf, 0.41887903f, kInf;
  return Space::box(-high, high);
}

TEST(Space, FlatSizes) {
  EXPECT_EQ(cartPoleLikeBox().flatSize(), 4);
  EXPECT_EQ(Space::box(Eigen::VectorXf::Zero(12), Eigen::VectorXf::Ones(12), {3, 2, 2}).flatSize(), 12);
  EXPECT_EQ(Space::discrete(5).flatSize(), 1);
  EXPECT_EQ(Space::multiDiscrete({3, 3, 2}).flatSize(), 3);
}

TEST(Space, BoxShapeDefaultsToLength) {
  const Space box = cartPoleLikeBox();
  EXPECT_EQ(box.kind, Space::Kind::Box);
  EXPECT_EQ(box.shape, std::vector<int>{4});
}

TEST(Space, BoxContainsRespectsBoundsSizeAndNaN) {
  const Space box = cartPoleLikeBox();
  EXPECT_TRUE(box.contains(Eigen::Vector4f(4.8f, 1e30f, -0.41887903f, -kInf)));
  EXPECT_FALSE(box.contains(Eigen::Vector4f(4.81f, 0, 0, 0)));
  EXPECT_FALSE(box.contains(Eigen::Vector4f(0, 0, 0.42f, 0)));
  EXPECT_FALSE(box.contains(Eigen::Vector4f(0, std::nanf(""), 0, 0)));
  EXPECT_FALSE(box.contains(Eigen::Vector3f(0, 0, 0)));
}

TEST(Space, DiscreteContainsOnlyValidIndices) {
  const Space d = Space::discrete(2);
  EXPECT_TRUE(d.contains(Eigen::VectorXf::Constant(1, 0.0f)));
  EXPECT_TRUE(d.contains(Eigen::VectorXf::Constant(1, 1.0f)));
  EXPECT_FALSE(d.contains(Eigen::VectorXf::Constant(1, 2.0f)));
  EXPECT_FALSE(d.contains(Eigen::VectorXf::Constant(1, -1.0f)));
  EXPECT_FALSE(d.contains(Eigen::VectorXf::Constant(1, 0.5f)));
  EXPECT_FALSE(d.contains(Eigen::VectorXf::Constant(1, std::nanf(""))));
  EXPECT_FALSE(d.contains(Eigen::Vector2f(0, 1)));

  const Space md = Space::multiDiscrete({3, 2});
  EXPECT_TRUE(md.contains(Eigen::Vector2f(2, 1)));
  EXPECT_FALSE(md.contains(Eigen::Vector2f(1, 2)));
  EXPECT_FALSE(md.contains(Eigen::VectorXf::Constant(1, 0.0f)));
}

TEST(Space, SamplesLieInsideAndAreDeterministic) {
  const Space spaces[] = {cartPoleLikeBox(), Space::box(Eigen::Vector2f(-2, 0), Eigen::Vector2f(2, kInf)),
                          Space::box(Eigen::Vector2f(-kInf, -1), Eigen::Vector2f(3, -1)), Space::discrete(3),
                          Space::multiDiscrete({4, 2, 7})};
  for (const Space& space : spaces) {
    Rng a(7), b(7);
    for (int i = 0; i < 500; ++i) {
      const Eigen::VectorXf x = space.sample(a);
      ASSERT_TRUE(space.contains(x)) << space.describe();
      ASSERT_EQ(x, space.sample(b));
    }
  }
}

TEST(Space, DiscreteSamplesCoverEveryChoice) {
  const Space d = Space::discrete(4);
  Rng rng(3);
  int seen[4] = {};
  for (int i = 0; i < 400; ++i) ++seen[static_cast<int>(d.sample(rng)[0])];
  for (int n : seen) EXPECT_GT(n, 60);
}

TEST(Space, UnboundedBoxSamplesStandardNormal) {
  const Space box = Space::box(Eigen::VectorXf::Constant(1, -kInf), Eigen::VectorXf::Constant(1, kInf));
  Rng rng(11);
  double sum = 0, sumSquares = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = box.sample(rng)[0];
    sum += x;
    sumSquares += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sumSquares / n, 1.0, 0.05);
}

TEST(Space, BoundedBoxSamplesUniformly) {
  const Space box = Space::box(Eigen::VectorXf::Constant(1, 2.0f), Eigen::VectorXf::Constant(1, 4.0f));
  Rng rng(5);
  double sum = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) sum += box.sample(rng)[0];
  EXPECT_NEAR(sum / n, 3.0, 0.02);
}

TEST(Space, Describe) {
  EXPECT_EQ(Space::box(Eigen::VectorXf::Constant(1, -2.0f), Eigen::VectorXf::Constant(1, 2.0f)).describe(),
            "Box(1,) [-2, 2]");
  EXPECT_EQ(Space::box(Eigen::VectorXf::Constant(4, -4.8f), Eigen::VectorXf::Constant(4, 4.8f)).describe(),
            "Box(4,) [-4.8, 4.8]");
  EXPECT_EQ(Space::box(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4), {1, 2, 2}).describe(),
            "Box(1, 2, 2) [0, 1]");
  EXPECT_EQ(cartPoleLikeBox().describe(), "Box(4,) low=[-4.8 -inf -0.418879 -inf] high=[4.8 inf 0.418879 inf]");
  EXPECT_EQ(Space::discrete(2).describe(), "Discrete(2)");
  EXPECT_EQ(Space::multiDiscrete({3, 3}).describe(), "MultiDiscrete([3 3])");
}

TEST(Space, InvalidDefinitionsThrowInputError) {
  EXPECT_THROW(Space::box(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(3)), InputError);
  EXPECT_THROW(Space::box(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Ones(4), {3}), InputError);
  EXPECT_THROW(Space::box(Eigen::VectorXf::Ones(1), Eigen::VectorXf::Zero(1)), InputError);
  EXPECT_THROW(Space::discrete(0), InputError);
  EXPECT_THROW(Space::multiDiscrete({}), InputError);
  EXPECT_THROW(Space::multiDiscrete({2, 0}), InputError);
}

}  // namespace
}  // namespace dojo::core
