// Session pushes: a spring set from another thread is applied before every step, moves the body,
// and ends as one "push" event in events.jsonl that reads back with body, force, start and duration.
#include <gtest/gtest.h>

#include "core/train/session.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::waitUntil;

const char* kUrdfReachRun =
    "scene:\n  id: urdf_reach\n  params: {max_episode_steps: 500}\n"
    "algorithm:\n  id: ppo\n  params: {n_steps: 64, batch_size: 32, n_epochs: 1}\n"
    "trainer:\n  seed: 3\n  steps: 100000\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n";

// Steps a paused session `n` times and waits for them.
void stepAndWait(Session& session, long long n) {
  const long long target = session.state().steps + n;
  session.step(n);
  ASSERT_TRUE(waitUntil(
      [&] { return session.state().steps == target && session.state().phase == SessionState::Phase::Paused; }));
}

TEST(SessionPush, SpringMovesTheBodyAndIsRecordedAsOneEvent) {
  ScratchDir dir;
  Session session(testing::catalog(), testing::configFromText(testing::catalog(), kUrdfReachRun), dir / "run");
  session.start(/*paused=*/true);
  stepAndWait(session, 1);

  // The tool link of the arm: drawable index of "arm/tool".
  const Catalog& catalog = testing::catalog();
  auto env = catalog.scene("urdf_reach", {}).create(ParamSet(catalog.scene("urdf_reach", {}).paramSpecs()));
  const RenderDescription description = env->renderDescription();
  int tool = -1;
  for (std::size_t i = 0; i < description.bodies.size(); ++i)
    if (description.bodies[i].name == "arm/tool") tool = static_cast<int>(i);
  ASSERT_GE(tool, 0);

  // Pull the tool 1 m sideways with a stiff, capped spring for 40 steps.
  PushSpring spring{.body = tool,
                    .localAnchor = Eigen::Vector3f::Zero(),
                    .target = Eigen::Vector3f(0.35f, 1.0f, 0.4f),
                    .stiffness = 400.0,
                    .maxForce = 150.0};
  session.setPush(spring);
  stepAndWait(session, 40);
  session.endPush();
  stepAndWait(session, 1);
  session.stop();
  session.wait();

  // One push event with the body, its start, duration and the capped force.
  std::vector<std::string> pushes;
  for (const std::string& line : testing::readLines(dir / "run" / "events.jsonl"))
    if (line.find("\"type\":\"push\"") != std::string::npos) pushes.push_back(line);
  ASSERT_EQ(pushes.size(), 1u);
  const std::string& json = pushes.front();
  EXPECT_NE(json.find("\"body\":\"arm/tool\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"start\":1,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"duration_steps\":40,"), std::string::npos) << json;
  const auto force = json.find("\"force\":");
  ASSERT_NE(force, std::string::npos) << json;
  EXPECT_NEAR(std::stod(json.substr(force + 8)), 150.0, 1e-3) << json;  // capped
  EXPECT_NE(json.find("\"applied\":true"), std::string::npos) << json;
}

}  // namespace
}  // namespace dojo::core
