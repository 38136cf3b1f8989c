// The procedural grasping objects and the wooden blocks (gripper-spec §1.4): determinism per id,
// every id generating within the width and mass limits, the split ranges and their errors, and the
// blocks' masses and sizes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/grasp_objects.h"
#include "core/sim/mass_properties.h"
#include "core/sim/random_object.h"
#include "core/sim/wooden_blocks.h"

namespace dojo::sim {
namespace {

TEST(RandomObject, SameIdGivesIdenticalGeometry) {
  for (int id : {0, 1, 357, 699, 700, 999}) {
    const RandomObject a = generateRandomObject(id);
    const RandomObject b = generateRandomObject(id);
    ASSERT_EQ(a.shape.pieces.size(), b.shape.pieces.size()) << id;
    for (std::size_t p = 0; p < a.shape.pieces.size(); ++p)
      EXPECT_EQ(a.shape.pieces[p].shape.vertices, b.shape.pieces[p].shape.vertices) << id;
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.color, b.color);
  }
  // Different ids differ.
  EXPECT_NE(generateRandomObject(3).shape.pieces.front().shape.vertices,
            generateRandomObject(4).shape.pieces.front().shape.vertices);
}

TEST(RandomObject, AllThousandIdsGenerateWithinTheLimits) {
  int pieceCounts[5] = {0, 0, 0, 0, 0};
  for (int id = 0; id < kRandomObjectCount; ++id) {
    const RandomObject object = generateRandomObject(id);
    ASSERT_EQ(object.shape.kind, ShapeKind::Compound);
    const std::size_t pieces = object.shape.pieces.size();
    ASSERT_GE(pieces, 1u);
    ASSERT_LE(pieces, 4u);
    ++pieceCounts[pieces];
    EXPECT_LE(object.narrowestWidth, 0.08f + 1e-6f) << id;
    const float largest = object.extents.maxCoeff();
    EXPECT_GE(largest, 0.035f - 1e-5f) << id;
    EXPECT_LE(largest, 0.085f + 1e-5f) << id;
    EXPECT_GE(object.mass, 0.02f) << id;
    EXPECT_LE(object.mass, 0.25f) << id;
    EXPECT_GE(object.density, 300.0f);
    EXPECT_LE(object.density, 1000.0f);
    // Recentred: the volume-weighted centroid is the origin.
    EXPECT_LT(massProperties(object.shape).centroid.norm(), 1e-4) << id;
  }
  for (int n = 1; n <= 4; ++n) EXPECT_GT(pieceCounts[n], 150) << n << " pieces";
}

TEST(RandomObject, SplitsAreFixedById) {
  EXPECT_EQ(objectSplitRange(ObjectSplit::Train).first, 0);
  EXPECT_EQ(objectSplitRange(ObjectSplit::Train).last, 699);
  EXPECT_EQ(objectSplitRange(ObjectSplit::Validation).first, 700);
  EXPECT_EQ(objectSplitRange(ObjectSplit::Validation).last, 849);
  EXPECT_EQ(objectSplitRange(ObjectSplit::Test).first, 850);
  EXPECT_EQ(objectSplitRange(ObjectSplit::Test).last, 999);
  EXPECT_NO_THROW(requireObjectInSplit(900, ObjectSplit::Test, {.key = "object_ids"}));
  try {
    requireObjectInSplit(900, ObjectSplit::Train, {.key = "scene.params.object_ids"});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "scene.params.object_ids");
    EXPECT_NE(std::string(e.what()).find("not in the train split (0–699)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(requireObjectInSplit(1000, ObjectSplit::Test, {.key = "k"}), core::InputError);
  EXPECT_THROW(requireObjectInSplit(-1, ObjectSplit::Train, {.key = "k"}), core::InputError);
  EXPECT_THROW(generateRandomObject(1000), std::out_of_range);
}

TEST(WoodenBlocks, MassesAndSizesFollowTheTable) {
  const float masses[] = {0.020f, 0.035f, 0.025f, 0.025f, 0.020f, 0.014f};
  const Eigen::Vector3f sizes[] = {{0.03f, 0.03f, 0.03f}, {0.03f, 0.06f, 0.03f},   {0.015f, 0.09f, 0.03f},
                                   {0.03f, 0.03f, 0.06f}, {0.04f, 0.03f, 0.0346f}, {0.03f, 0.05f, 0.02f}};
  for (int b = 0; b < kWoodenBlockCount; ++b) {
    const BodySpec body = woodenBlockBody(static_cast<WoodenBlock>(b), "block");
    EXPECT_FLOAT_EQ(body.mass, masses[b]) << woodenBlockName(static_cast<WoodenBlock>(b));
    EXPECT_FLOAT_EQ(body.material.friction, 1.0f);
    // Full extents (the cylinder's size is radius and length).
    Eigen::Vector3f extents = body.shape.size;
    if (body.shape.kind == ShapeKind::Cylinder)
      extents = Eigen::Vector3f(2 * body.shape.size.x(), 2 * body.shape.size.x(), body.shape.size.y());
    EXPECT_TRUE(extents.isApprox(sizes[b], 2e-3f))
        << woodenBlockName(static_cast<WoodenBlock>(b)) << ": " << extents.transpose();
    if (body.shape.kind == ShapeKind::ConvexMesh) {
      EXPECT_LT(massProperties(body.shape).centroid.norm(), 1e-5) << "mesh centred on its centroid";
    }
  }
  EXPECT_FLOAT_EQ(woodenBlockBody(WoodenBlock::Cylinder, "c").material.rollingFriction, 0.004f);
}

TEST(GraspObjects, PreviewBodiesForBothSets) {
  const BodySpec random = graspObjectBody(GraspObjectSet::Random, 900, "preview");
  EXPECT_EQ(random.shape.kind, ShapeKind::Compound);
  EXPECT_EQ(random.mass, generateRandomObject(900).mass);
  EXPECT_EQ(graspObjectBody(GraspObjectSet::Blocks, 5, "b").mass, 0.014f);
  EXPECT_THROW(graspObjectBody(GraspObjectSet::Blocks, 6, "b"), std::out_of_range);
  // A world accepts every block and a random object.
  World world;
  for (int b = 0; b < kWoodenBlockCount; ++b)
    world.addBody(graspObjectBody(GraspObjectSet::Blocks, b, "b" + std::to_string(b)));
  world.addBody(random);
  for (int s = 0; s < 10; ++s) world.step();
  EXPECT_EQ(world.numBodies(), kWoodenBlockCount + 1);
}

}  // namespace
}  // namespace dojo::sim
