// Camera sensors on worlds: the mount's pose composed with the extrinsic, the mask over bodies and
// robot links, per-episode randomization within its ranges and deterministic per seed, mount and
// range errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/camera_frustum.h"
#include "core/sim/camera_observation.h"
#include "core/sim/camera_randomization.h"
#include "core/sim/camera_sample_io.h"
#include "core/sim/camera_sensor.h"
#include "core/sim/humanoid_upper_body.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

// Looks straight down: the camera's z along the world's −z (180° about x).
const Eigen::Quaternionf kLookDown(0.0f, 1.0f, 0.0f, 0.0f);

// A floor, a static box on it and a dynamic marker body high above.
void buildTable(World& world) {
  world.addBody({.name = "floor", .shape = {ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)}});
  world.addBody({.name = "crate",
                 .shape = {ShapeKind::Box, Eigen::Vector3f(0.1f, 0.1f, 0.2f)},
                 .pose = {.position = Eigen::Vector3f(0, 0, 0.1f)}});
  world.addBody({.name = "holder",
                 .shape = {ShapeKind::Sphere, Eigen::Vector3f(0.01f, 0, 0)},
                 .pose = {.position = Eigen::Vector3f(0.5f, 0.5f, 1.0f)}});
}

CameraConfig fixedCamera() {
  CameraConfig config;
  config.focalJitter = config.principalJitter = config.translationJitter = config.rotationJitter = 0.0;
  return config;
}

TEST(CameraSensor, FixedCameraSeesFloorAndBoxAtTheirHeights) {
  World world;
  buildTable(world);
  CameraConfig config = fixedCamera();
  config.position = {0.0, 0.0, 0.8};
  config.rotation = {0.0, 1.0, 0.0, 0.0};
  CameraSensor camera(world, config, "top");
  CameraImage image;
  camera.render(world, image);
  // The box top is 0.6 m below the camera, the floor 0.8 m; the mask names the world's bodies.
  EXPECT_NEAR(image.depthAt(32, 32), 0.6, 1e-6);
  EXPECT_EQ(image.maskAt(32, 32), world.findBody("crate"));
  EXPECT_NEAR(image.depthAt(2, 2), 0.8, 1e-6);
  EXPECT_EQ(image.maskAt(2, 2), world.findBody("floor"));
  EXPECT_EQ(image.rgb.size(), 3u * 64 * 64);
}

TEST(CameraSensor, MountedCameraFollowsItsBody) {
  World world;
  buildTable(world);
  CameraConfig config = fixedCamera();
  config.mount = "holder";
  config.position = {0.0, 0.0, -0.05};
  config.rotation = {0.0, 1.0, 0.0, 0.0};
  CameraSensor camera(world, config, "eye");
  EXPECT_EQ(camera.mountIndex(), world.findBody("holder"));
  // Moving the holder over the box moves the camera with it: 0.95 m above the floor, 0.75 above the box.
  world.setBodyPose(world.findBody("holder"), {.position = Eigen::Vector3f(0, 0, 1.0f)});
  const Pose at = camera.worldPose(world);
  EXPECT_NEAR((at.position - Eigen::Vector3f(0, 0, 0.95f)).norm(), 0.0f, 1e-6f);
  CameraImage image;
  camera.render(world, image, false);
  EXPECT_NEAR(image.depthAt(32, 32), 0.75, 1e-6);
  EXPECT_EQ(image.maskAt(32, 32), world.findBody("crate"));
  EXPECT_TRUE(image.rgb.empty());
}

TEST(CameraSensor, MountsOnARobotLinkAndSeesTheRobotInTheMask) {
  World world;
  buildTable(world);
  HumanoidUpperBodyConfig humanoid;
  world.addRobot(buildHumanoidUpperBody(humanoid, {.position = Eigen::Vector3f(0, 0, 0.6f)}, "icub"));
  CameraConfig config = fixedCamera();
  config.mount = "icub/base";
  config.position = {0.0, 0.0, 0.4};
  config.rotation = {0.0, 1.0, 0.0, 0.0};
  CameraSensor camera(world, config);
  CameraImage image;
  camera.render(world, image);
  // Looking down from above the torso, the centre pixel shows the torso's top (0.25 m below).
  const int base = camera.geometry().findPart("icub/base");
  EXPECT_EQ(base, world.numBodies());
  EXPECT_EQ(image.maskAt(32, 32), base);
  EXPECT_NEAR(image.depthAt(32, 32), 0.4 - 0.15, 1e-6);
  EXPECT_GE(camera.geometry().findPart("icub/left_palm"), 0);
}

TEST(CameraSensor, UnknownMountAndBadSettingsAreInputErrors) {
  World world;
  buildTable(world);
  CameraConfig config = fixedCamera();
  config.mount = "crat";
  try {
    CameraSensor camera(world, config, "eye");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "cameras.eye.mount");
    EXPECT_NE(e.message().find("did you mean 'crate'"), std::string::npos) << e.what();
  }
  config.mount.clear();
  config.far = 0.01;
  EXPECT_THROW(CameraSensor(world, config, "eye"), core::InputError);
}

TEST(CameraRandomization, StaysWithinItsRangesAndCoversThem) {
  const CameraConfig config;  // the seed's ranges: ±4 px, ±2 px, 2 mm, 0.0349 rad
  const CameraSample nominal = nominalCameraSample(config);
  core::Rng rng(7);
  double maxFx = 0, maxCy = 0, maxShift = 0, maxAngle = 0;
  for (int i = 0; i < 2000; ++i) {
    const CameraSample s = randomizeCamera(config, rng);
    maxFx = std::max(maxFx, std::abs(s.intrinsics.fx - nominal.intrinsics.fx));
    maxCy = std::max(maxCy, std::abs(s.intrinsics.cy - nominal.intrinsics.cy));
    EXPECT_LE(std::abs(s.intrinsics.fy - nominal.intrinsics.fy), 4.0);
    EXPECT_LE(std::abs(s.intrinsics.cx - nominal.intrinsics.cx), 2.0);
    EXPECT_EQ(s.intrinsics.width, 64);
    EXPECT_EQ(s.intrinsics.near, 0.02);
    const double shift = (s.extrinsic.position - nominal.extrinsic.position).norm();
    const double angle = s.extrinsic.orientation.angularDistance(nominal.extrinsic.orientation);
    EXPECT_LE(shift, 0.002 + 1e-7);
    EXPECT_LE(angle, 0.0349 + 1e-4);
    maxShift = std::max(maxShift, shift);
    maxAngle = std::max(maxAngle, angle);
  }
  // Uniform draws come close to every bound.
  EXPECT_GT(maxFx, 3.9);
  EXPECT_GT(maxCy, 1.95);
  EXPECT_GT(maxShift, 0.00195);
  EXPECT_GT(maxAngle, 0.034);
}

TEST(CameraRandomization, SameSeedSameCameraOtherSeedOther) {
  const CameraConfig config;
  core::Rng a(11), b(11), c(12);
  for (int i = 0; i < 5; ++i) {
    const CameraSample sa = randomizeCamera(config, a);
    const CameraSample sb = randomizeCamera(config, b);
    const CameraSample sc = randomizeCamera(config, c);
    EXPECT_EQ(sa.intrinsics.fx, sb.intrinsics.fx);
    EXPECT_EQ(sa.intrinsics.cy, sb.intrinsics.cy);
    EXPECT_EQ(sa.extrinsic.position, sb.extrinsic.position);
    EXPECT_EQ(sa.extrinsic.orientation.coeffs(), sb.extrinsic.orientation.coeffs());
    EXPECT_NE(sa.intrinsics.fx, sc.intrinsics.fx);
  }
}

TEST(CameraRandomization, ZeroRangesGiveTheNominalCamera) {
  const CameraConfig config = fixedCamera();
  core::Rng rng(3);
  const CameraSample s = randomizeCamera(config, rng);
  const CameraSample n = nominalCameraSample(config);
  EXPECT_EQ(s.intrinsics.fx, n.intrinsics.fx);
  EXPECT_EQ(s.intrinsics.cx, n.intrinsics.cx);
  EXPECT_EQ(s.extrinsic.position, n.extrinsic.position);
  EXPECT_NEAR(s.extrinsic.orientation.angularDistance(n.extrinsic.orientation), 0.0f, 1e-6f);
}

TEST(CameraSensor, RandomizedRenderIsDeterministicPerSeed) {
  World world;
  buildTable(world);
  CameraConfig config;
  config.position = {0.02, 0.01, 0.8};
  config.rotation = {0.0, 1.0, 0.0, 0.0};
  CameraSensor camera(world, config);
  CameraImage first, second;
  core::Rng a(5), b(5);
  camera.randomize(a);
  camera.render(world, first);
  camera.randomize(b);
  camera.render(world, second);
  EXPECT_EQ(first.depth, second.depth);
  EXPECT_EQ(first.mask, second.mask);
  EXPECT_EQ(first.rgb, second.rgb);
}

TEST(CameraFrustum, IsAClosedPyramidThroughTheImageCorners) {
  const CameraConfig config;
  const core::BodyVisual frustum = cameraFrustumVisual(config, 0.1f, "eye");
  ASSERT_EQ(frustum.meshVertices.cols(), 5);
  ASSERT_EQ(frustum.meshTriangles.cols(), 6);
  // Corner (0, 0) of the image at 0.1 m: ((0 − cx)/fx, (0 − cy)/fy, 1)·0.1.
  EXPECT_NEAR(frustum.meshVertices(0, 1), -32.19 / 69.76 * 0.1, 1e-6);
  EXPECT_NEAR(frustum.meshVertices(1, 1), -32.0 / 77.25 * 0.1, 1e-6);
  EXPECT_NEAR(frustum.meshVertices(2, 1), 0.1, 1e-7);
  // Outward faces enclose the pyramid's volume: base area × height / 3.
  double volume = 0.0;
  for (Eigen::Index t = 0; t < 6; ++t) {
    const Eigen::Vector3d a = frustum.meshVertices.col(frustum.meshTriangles(0, t)).cast<double>();
    const Eigen::Vector3d b = frustum.meshVertices.col(frustum.meshTriangles(1, t)).cast<double>();
    const Eigen::Vector3d c = frustum.meshVertices.col(frustum.meshTriangles(2, t)).cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  const double base = (64.0 / 69.76 * 0.1) * (64.0 / 77.25 * 0.1);
  EXPECT_NEAR(volume, base * 0.1 / 3.0, 1e-7);
}

TEST(CameraObservation, WritesChannelMajorPlanesAndBlanksChosenDrawables) {
  // A 2 × 1 image: pixel 0 shows drawable 1, pixel 1 drawable 0.
  CameraImage image{.width = 2, .height = 1, .depth = {0.5f, 0.7f}, .rgb = {10, 20, 30, 40, 50, 60}, .mask = {1, 0}};
  std::vector<float> depth(2), rgbd(8);
  writeCameraObservation(image, CameraObservation::Depth, {}, depth.data());
  EXPECT_EQ(depth, (std::vector<float>{0.5f, 0.7f}));
  writeCameraObservation(image, CameraObservation::Rgbd, {0, 1}, rgbd.data());
  EXPECT_EQ(rgbd, (std::vector<float>{10, 40, 20, 50, 30, 60, 0.0f, 0.7f}));
  EXPECT_EQ(cameraObservationChannels(CameraObservation::Rgbd), 4);
  image.rgb.clear();
  EXPECT_THROW(writeCameraObservation(image, CameraObservation::Rgbd, {}, rgbd.data()), std::invalid_argument);
}

TEST(CameraRandomization, SampleSurvivesASnapshotBitForBit) {
  core::Rng rng(9);
  const CameraSample sample = randomizeCamera(CameraConfig{}, rng);
  core::BinaryWriter out;
  writeCameraSample(out, sample);
  core::BinaryReader in(out.bytes(), "camera");
  const CameraSample back = readCameraSample(in);
  EXPECT_EQ(back.intrinsics.fx, sample.intrinsics.fx);
  EXPECT_EQ(back.intrinsics.cy, sample.intrinsics.cy);
  EXPECT_EQ(back.intrinsics.far, sample.intrinsics.far);
  EXPECT_EQ(back.extrinsic.position, sample.extrinsic.position);
  EXPECT_EQ(back.extrinsic.orientation.coeffs(), sample.extrinsic.orientation.coeffs());
  // A corrupt one is refused.
  CameraSample bad = sample;
  bad.intrinsics.far = bad.intrinsics.near / 2;
  core::BinaryWriter badOut;
  writeCameraSample(badOut, bad);
  core::BinaryReader badIn(badOut.bytes(), "camera");
  EXPECT_THROW(readCameraSample(badIn), core::InputError);
}

}  // namespace
}  // namespace dojo::sim
