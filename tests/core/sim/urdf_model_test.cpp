// URDF robots: the shipped files parse and build, bad files are refused with file, line and
// element, meshes (STL, OBJ) become hulls, the multibody frames follow the URDF, and the crawler
// URDF matches the native crawler builder (skipped until that builder is registered).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "core/base/input_error.h"
#include "core/base/resource_dir.h"
#include "core/params/param_binding.h"
#include "core/sim/robot_builder.h"
#include "core/sim/scene_file.h"
#include "core/sim/urdf_mesh.h"
#include "core/sim/urdf_robot.h"
#include "core/sim/world.h"

namespace dojo::sim {
namespace {

const std::filesystem::path kRobots = core::resourceDir() / "robots";
const std::filesystem::path kBad = std::filesystem::path(DOJO_TESTDATA_DIR) / "bad";

// A scratch folder removed at the end of the test.
struct Scratch {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("urdf_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() { std::filesystem::create_directories(dir); }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

// The InputError a load throws (fails the test when there is none).
core::InputError loadError(const std::filesystem::path& path) {
  try {
    loadUrdfModel(path);
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded";
  return core::InputError({}, "");
}

TEST(UrdfModel, TestArmParsesWithItsJointsLimitsAndShapes) {
  const UrdfModel model = loadUrdfModel(kRobots / "test_arm.urdf");
  EXPECT_EQ(model.name, "test_arm");
  ASSERT_EQ(model.links.size(), 6u);
  ASSERT_EQ(model.joints.size(), 5u);
  const std::vector<std::string> order = {"pedestal", "upper_arm", "forearm", "wrist_link", "hand", "tool"};
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(model.links[i].name, order[i]);
  EXPECT_EQ(model.links[0].mass, 0.0);
  EXPECT_EQ(model.joints[0].type, UrdfJointType::Revolute);
  EXPECT_EQ(model.joints[2].type, UrdfJointType::Continuous);
  EXPECT_EQ(model.joints[3].type, UrdfJointType::Prismatic);
  EXPECT_EQ(model.joints[4].type, UrdfJointType::Fixed);
  EXPECT_DOUBLE_EQ(model.joints[0].lower, -2.6);
  EXPECT_DOUBLE_EQ(model.joints[0].effort, 40.0);
  EXPECT_DOUBLE_EQ(model.joints[0].velocity, 3.0);
  EXPECT_DOUBLE_EQ(model.joints[0].damping, 0.1);
  EXPECT_TRUE(std::isinf(model.joints[2].lower) && std::isinf(model.joints[2].upper));
  // The upper arm's mesh is a hexagonal prism: 12 vertices, all on the hull.
  const UrdfCollision& mesh = model.links[1].collisions.at(0);
  EXPECT_EQ(mesh.shape.kind, ShapeKind::ConvexMesh);
  EXPECT_EQ(mesh.meshVertices, 12);
  EXPECT_EQ(mesh.hullVertices, 12);
  EXPECT_NEAR(mesh.shape.size.z(), 0.3f, 1e-6f);
  EXPECT_EQ(model.links[2].collisions.size(), 2u);
  EXPECT_EQ(model.links[2].collisions[0].shape.kind, ShapeKind::Cylinder);
  EXPECT_EQ(model.links[2].line, 31);
}

TEST(UrdfModel, NonDiagonalInertiaIsDiagonalisedIntoThePrincipalFrame) {
  // ixx = iyy = 0.0095, ixy = 0.0004: moments 0.0091 and 0.0099 about the xy diagonals.
  const UrdfModel model = loadUrdfModel(kRobots / "test_arm.urdf");
  const UrdfLink& arm = model.links[1];
  std::vector<double> moments(arm.principalMoments.data(), arm.principalMoments.data() + 3);
  std::sort(moments.begin(), moments.end());
  EXPECT_NEAR(moments[0], 0.001, 1e-12);
  EXPECT_NEAR(moments[1], 0.0091, 1e-12);
  EXPECT_NEAR(moments[2], 0.0099, 1e-12);
  // R · diag(moments) · Rᵀ is the URDF tensor.
  const Eigen::Matrix3d r = arm.principalFrame.orientation.toRotationMatrix().cast<double>();
  const Eigen::Matrix3d back = r * arm.principalMoments.asDiagonal() * r.transpose();
  EXPECT_TRUE(back.isApprox(arm.inertia, 1e-6)) << back;
  EXPECT_GT(r.determinant(), 0.0);
}

TEST(UrdfModel, CrawlerParsesWithTheSpecsMassesAndLimits) {
  const UrdfModel model = loadUrdfModel(kRobots / "crawler.urdf");
  ASSERT_EQ(model.links.size(), 13u);
  ASSERT_EQ(model.joints.size(), 12u);
  double total = 0.0;
  for (const auto& link : model.links) total += link.mass;
  EXPECT_NEAR(total, 32.2, 1e-9);  // 20 + 4 × (2 + 1) and the four 0.05 kg yaw links
  EXPECT_EQ(model.links[0].collisions.size(), 1u);
  EXPECT_EQ(model.links[2].collisions.size(), 3u);  // thigh: cylinder and two end spheres
  EXPECT_NEAR(model.joints[1].lower, -60.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_NEAR(model.joints[2].upper, 150.0 * std::numbers::pi / 180.0, 1e-6);
}

TEST(UrdfRobot, MultibodyJointPivotsAndAxesFollowTheUrdfOrigins) {
  // The test arm at the origin: the shoulder pivot 0.1 m above the pedestal frame, the elbow 0.3 m
  // above that, its axis the elbow origin's rotated y (pitch 90° keeps y).
  const UrdfModel model = loadUrdfModel(kRobots / "test_arm.urdf");
  World world;
  const int r = world.addRobot(urdfRobotSpec(model, {}, {}, "arm"));
  const MultiBodyRobot& robot = world.robot(r);
  EXPECT_LT((robot.jointPivot(0) - Eigen::Vector3f(0, 0, 0.1f)).norm(), 1e-5f);
  EXPECT_LT((robot.jointAxis(0) - Eigen::Vector3f::UnitZ()).norm(), 1e-5f);
  EXPECT_LT((robot.jointPivot(1) - Eigen::Vector3f(0, 0, 0.4f)).norm(), 1e-5f);
  EXPECT_LT((robot.jointAxis(1) - Eigen::Vector3f::UnitY()).norm(), 1e-5f);
  // The forearm points along the elbow frame's z, which pitch 90° turns onto world +x; the wrist
  // pivot is 0.25 m along it, and the tool 0.25 + 0.04 + 0.06 m out (slide at its lower limit 0).
  EXPECT_LT((robot.jointPivot(2) - Eigen::Vector3f(0.25f, 0, 0.4f)).norm(), 1e-5f);
  const Pose tool = robot.linkPose(robot.findLink("tool"));
  EXPECT_LT((tool.position - Eigen::Vector3f(0.35f, 0, 0.4f)).norm(), 1e-5f) << tool.position.transpose();
  // Continuous joints have no limit; the prismatic slide is one.
  EXPECT_TRUE(std::isinf(robot.spec().links[2].upper));
  EXPECT_TRUE(robot.isPrismatic(3));
}

TEST(UrdfRobot, HoldsItsPoseAgainstGravityAndMovesToATarget) {
  // Fixed base, servos of 40 / 20 N·m: after 1 s with the elbow target at 0.5 rad the elbow is there.
  World world(WorldSettings{.timeStep = 0.005});
  const int r = world.addRobot(urdfRobotSpec(loadUrdfModel(kRobots / "test_arm.urdf"), {}, {}, "arm"));
  MultiBodyRobot& robot = world.robot(r);
  robot.setMotorTarget(1, 0.5);
  for (int s = 0; s < 200; ++s) world.step();
  EXPECT_NEAR(robot.jointAngle(1), 0.5, 0.02);
  EXPECT_NEAR(robot.jointAngle(0), 0.0, 0.01);
}

TEST(UrdfRobot, ExternalForceOnALinkMovesIt) {
  // A passive push: the shoulder motor can hold 40 N·m; 200 N at 0.35 m is 70 N·m about z.
  World world(WorldSettings{.timeStep = 0.005});
  world.addRobot(urdfRobotSpec(loadUrdfModel(kRobots / "test_arm.urdf"), {}, {}, "arm"));
  const int tool = 1 + world.robot(0).findLink("tool");  // drawables: base, then links
  const Eigen::Vector3f before = world.robot(0).linkPose(tool - 1).position;
  for (int s = 0; s < 100; ++s) {
    const Eigen::Vector3f at = world.robot(0).linkPose(tool - 1).position;
    ASSERT_TRUE(world.applyExternalForce(tool, at, Eigen::Vector3f(0, 200, 0)));
    world.step();
  }
  EXPECT_GT(world.robot(0).linkPose(tool - 1).position.y() - before.y(), 0.05f);
  EXPECT_FALSE(world.applyExternalForce(0, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX()));  // fixed base
  EXPECT_FALSE(world.applyExternalForce(99, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX()));
}

TEST(UrdfModel, BadFilesNameFileLineAndElement) {
  struct Case {
    const char* file;
    int line;
    const char* key;
    const char* message;
  };
  const Case cases[] = {
      {"urdf_missing_link.urdf", 6, "joint[j1].child", "link 'arm' is not defined"},
      {"urdf_cycle.urdf", 4, "link[a]", "cycle"},
      {"urdf_zero_mass.urdf", 6, "link[arm].inertial.mass", "needs a mass > 0"},
      {"urdf_missing_mesh.urdf", 6, "link[base].collision[0].mesh", "not found"},
      {"urdf_malformed.urdf", 4, "xml", "malformed XML"},  // the <collision> left open
  };
  for (const Case& c : cases) {
    const core::InputError e = loadError(kBad / c.file);
    EXPECT_EQ(e.where().file, (kBad / c.file).string()) << c.file;
    EXPECT_EQ(e.where().line, c.line) << c.file << ": " << e.what();
    EXPECT_EQ(e.where().key, c.key) << c.file << ": " << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
}

TEST(UrdfModel, UnsupportedJointsAndLiburdfdomRefusalsAreInputErrors) {
  Scratch scratch;
  const auto floating = scratch.write("floating.urdf", R"(<robot name="r"><link name="a"/>
<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j" type="floating"><parent link="a"/><child link="b"/></joint></robot>)");
  EXPECT_EQ(loadError(floating).where().key, "joint[j].type");
  EXPECT_EQ(loadError(floating).where().line, 3);
  // A revolute joint without <limit>: liburdfdom refuses it; its reason is kept, nothing printed.
  const auto noLimit = scratch.write("nolimit.urdf", R"(<robot name="r"><link name="a"/>
<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint></robot>)");
  const core::InputError e = loadError(noLimit);
  EXPECT_EQ(e.where().key, "robot");
  EXPECT_NE(e.message().find("liburdfdom"), std::string::npos) << e.what();
  EXPECT_EQ(loadError(scratch.dir / "absent.urdf").where().key, "file");
}

TEST(UrdfMesh, StlAndObjGiveTheSameHull) {
  // A unit tetrahedron as ASCII STL and as OBJ, scaled by 2 along x.
  Scratch scratch;
  const auto stl = scratch.write("tet.stl", R"(solid tet
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tet
)");
  const auto obj = scratch.write("tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const Eigen::Vector3f scale(2, 1, 1);
  for (const auto& path : {stl, obj}) {
    const Eigen::Matrix3Xf v = loadMeshVertices(path, scale);
    EXPECT_EQ(v.cols(), 4) << path;
    EXPECT_FLOAT_EQ(v.row(0).maxCoeff(), 2.0f) << path;
    EXPECT_FLOAT_EQ(v.row(2).maxCoeff(), 1.0f) << path;
  }
  EXPECT_THROW(loadMeshVertices(scratch.write("junk.stl", "not a mesh"), scale), std::runtime_error);
  // Through a URDF, relative to the URDF's folder, with scale.
  const auto urdf = scratch.write("m.urdf", R"(<robot name="m"><link name="a"><collision><geometry>
<mesh filename="tet.stl" scale="2 1 1"/></geometry></collision></link></robot>)");
  const UrdfModel model = loadUrdfModel(urdf);
  EXPECT_EQ(model.links[0].collisions[0].hullVertices, 4);
  EXPECT_FLOAT_EQ(model.links[0].collisions[0].shape.size.x(), 2.0f);
}

TEST(UrdfBuilder, SceneFileResolvesTheUrdfNextToIt) {
  const SceneDescription scene = loadSceneFile(core::resourceDir() / "scenes/urdf_arm_reach.yaml");
  World world(scene.world);
  buildWorld(scene, world);
  ASSERT_EQ(world.numRobots(), 1);
  EXPECT_EQ(world.robot(0).numJoints(), 5);
  const SceneDescription crawler = loadSceneFile(core::resourceDir() / "scenes/crawler_urdf.yaml");
  World crawlerWorld(crawler.world);
  buildWorld(crawler, crawlerWorld);
  EXPECT_EQ(crawlerWorld.robot(0).numJoints(), 12);
  // Dropped on the floor from 2.15 m, it comes to rest above it.
  for (int s = 0; s < 300; ++s) crawlerWorld.step();
  const float z = crawlerWorld.robot(0).linkPose(-1).position.z();
  EXPECT_GT(z, 0.3f);
  EXPECT_LT(z, 2.15f);
}

// One joint of a built robot in world terms, with the axis sign fixed (x, then y, then z positive).
struct WorldJoint {
  Eigen::Vector3f pivot, axis;
  double lower, upper;
};
std::vector<WorldJoint> worldJoints(const MultiBodyRobot& robot) {
  std::vector<WorldJoint> out;
  for (int j = 0; j < robot.numJoints(); ++j) {
    if (robot.spec().links[static_cast<std::size_t>(j)].fixed) continue;
    WorldJoint w{robot.jointPivot(j), robot.jointAxis(j), robot.spec().links[static_cast<std::size_t>(j)].lower,
                 robot.spec().links[static_cast<std::size_t>(j)].upper};
    const Eigen::Vector3f& a = w.axis;
    const float lead = std::abs(a.x()) > 1e-4f ? a.x() : std::abs(a.y()) > 1e-4f ? a.y() : a.z();
    if (lead < 0.0f) w = {w.pivot, -w.axis, -w.upper, -w.lower};
    out.push_back(w);
  }
  return out;
}

TEST(UrdfRoundTrip, CrawlerUrdfMatchesTheNativeCrawler) {
  const RobotBuilderRegistry& registry = robotBuilderRegistry();
  if (std::none_of(registry.entries().begin(), registry.entries().end(),
                   [](const RobotBuilderEntry& e) { return e.id == "crawler"; }))
    GTEST_SKIP() << "the native 'crawler' robot builder is not registered in this build (it comes with the "
                    "crawler branch); nothing to compare the URDF with";
  const RobotBuilderEntry& native = registry.find("crawler", {}, "robot builder");
  World nativeWorld, urdfWorld;
  Pose pose;
  pose.position = Eigen::Vector3f(0, 0, 2.15f);
  const core::ParamSet params(native.paramSpecs());
  nativeWorld.addRobot(native.build(params, pose, "native"));
  urdfWorld.addRobot(urdfRobotSpec(loadUrdfModel(kRobots / "crawler.urdf"), {}, pose, "urdf"));
  const MultiBodyRobot& a = nativeWorld.robot(0);
  const MultiBodyRobot& b = urdfWorld.robot(0);

  // Masses: the base and the same multiset of link masses.
  EXPECT_FLOAT_EQ(a.spec().baseMass, b.spec().baseMass);
  std::vector<float> ma, mb;
  for (const auto& l : a.spec().links) ma.push_back(l.mass);
  for (const auto& l : b.spec().links) mb.push_back(l.mass);
  std::sort(ma.begin(), ma.end());
  std::sort(mb.begin(), mb.end());
  EXPECT_EQ(ma, mb);

  // Joint frames and limits: every native joint has a URDF joint at the same pivot with the same
  // axis and limits (matched by pivot and axis, so link order and names may differ).
  const auto ja = worldJoints(a), jb = worldJoints(b);
  ASSERT_EQ(ja.size(), jb.size());
  for (const WorldJoint& x : ja) {
    const auto match = std::find_if(jb.begin(), jb.end(), [&](const WorldJoint& y) {
      return (x.pivot - y.pivot).norm() < 1e-4f && (x.axis - y.axis).norm() < 1e-4f;
    });
    ASSERT_NE(match, jb.end()) << "no URDF joint at " << x.pivot.transpose() << " axis " << x.axis.transpose();
    EXPECT_NEAR(x.lower, match->lower, 1e-5);
    EXPECT_NEAR(x.upper, match->upper, 1e-5);
  }
}

}  // namespace
}  // namespace dojo::sim
