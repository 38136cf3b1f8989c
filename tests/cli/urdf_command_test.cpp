// robodojo urdf: the shipped URDFs print as they will be built, as text and as JSON, and a URDF
// robot trains with PPO through a scene file (`urdf_reach`).
#include <gtest/gtest.h>

#include "core/base/resource_dir.h"
#include "process_runner.h"

namespace dojo::cli_test {
namespace {

const std::filesystem::path kRobots = core::resourceDir() / "robots";

TEST(UrdfCommand, PrintsTheTestArmAsText) {
  ScratchDir scratch;
  const ProcessResult r = runRobodojo({"urdf", (kRobots / "test_arm.urdf").string()}, scratch.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("robot test_arm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 links, 5 joints (4 moving)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("base fixed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joint wrist (line 38): continuous forearm -> wrist_link"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("limits [-inf, inf], effort 5, velocity 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("convex_mesh"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(12 vertices, 12 on the hull)"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // liburdfdom's console output is captured
}

TEST(UrdfCommand, PrintsTheCrawlerAsJson) {
  ScratchDir scratch;
  const ProcessResult r = runRobodojo({"urdf", "--json", (kRobots / "crawler.urdf").string()}, scratch.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_NE(r.out.find("\"name\":\"crawler\""), std::string::npos);
  EXPECT_NE(r.out.find("\"fixed_base\":false"), std::string::npos);
  EXPECT_NE(r.out.find("\"name\":\"leg2_knee\""), std::string::npos);
  EXPECT_NE(r.out.find("\"effort\":20000"), std::string::npos);
  EXPECT_NE(r.out.find("\"type\":\"revolute\""), std::string::npos);
}

TEST(UrdfCommand, AUrdfRobotTrainsWithPpo) {
  ScratchDir scratch;
  const ProcessResult r = runRobodojo({"train", "--scene", "urdf_reach", "--algo", "ppo", "--steps", "600", "--set",
                                       "trainer.eval_every=0", "--set", "algorithm.n_steps=128", "--out", "run"},
                                      scratch.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(scratch.path() / "run" / "metrics.csv"));
  EXPECT_TRUE(std::filesystem::exists(scratch.path() / "run" / "train.csv"));
}

}  // namespace
}  // namespace dojo::cli_test
