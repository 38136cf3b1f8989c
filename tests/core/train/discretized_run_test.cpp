// The run-level action discretization end to end on the counting test scene (Box [−1, 1] action):
// the resolver checks the learner against the discretized space and refuses bad settings at
// their line, the run env hands the learner the pads, and a BDQ session trains, resumes and
// restores through it.
#include <gtest/gtest.h>

#include "core/train/restored_run.h"
#include "core/train/run_env.h"
#include "core/train/session.h"
#include "tests/core/train/test_scene_catalog.h"
#include "tests/core/train/train_test_support.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::testSceneCatalog;

// A short BDQ run on the counting scene with `pads` pads (omitted when 0).
std::string bdqRunYaml(int pads, long long steps = 160) {
  std::string text =
      "scene:\n  id: counting\n  params: {episode_length: 5}\n"
      "algorithm:\n  id: bdq\n  params: {learning_starts: 20, buffer_size: 500, batch_size: 8}\n"
      "trainer:\n  seed: 3\n  steps: " +
      std::to_string(steps) +
      "\n  n_envs: 2\n  eval_every: 80\n  eval_episodes: 2\n  checkpoint_every: 80\n  log_every: 0\n"
      "  record_best: false\n  record_latest: false\n";
  if (pads != 0) text += "  discretize_pads: " + std::to_string(pads) + "\n";
  return text;
}

template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DiscretizedRun, TheLearnerSeesThePadsAndTheSceneTheirValues) {
  const RunConfig config = testing::configFromText(testSceneCatalog(), bdqRunYaml(5));
  EXPECT_EQ(config.trainer.number("discretize_pads"), 5);
  const auto env = makeRunEnv(testSceneCatalog(), config);
  EXPECT_EQ(env->behaviour(0).actionSpace.describe(), "MultiDiscrete([5])");
  env->reset(1);
  env->batch(0).actions << 1.0f, 4.0f;  // −0.5 and 1
  env->step();
  EXPECT_DOUBLE_EQ(env->batch(0).rewardTerms(0, 0), -0.5);
  EXPECT_DOUBLE_EQ(env->batch(0).rewardTerms(0, 1), 1.0);
  // DQN on the seed's one-dimension-at-a-time choices: Discrete(n·P).
  const RunConfig dqn =
      testing::configFromText(testSceneCatalog(),
                              "scene: {id: counting}\nalgorithm: {id: dqn}\ntrainer:\n  discretize_pads: 4\n"
                              "  discretize_mode: one_at_a_time\n");
  EXPECT_EQ(makeRunEnv(testSceneCatalog(), dqn)->behaviour(0).actionSpace.describe(), "Discrete(4)");
}

TEST(DiscretizedRun, BadSettingsAreRefusedWhereTheyWereGiven) {
  // One pad, in the file: its line and key.
  const std::string one = errorOf([] { testing::configFromText(testSceneCatalog(), bdqRunYaml(1)); });
  EXPECT_NE(one.find("test.yaml:17:20:"), std::string::npos) << one;
  EXPECT_NE(one.find("trainer.discretize_pads: must be 0 (off) or 2 to 33, got 1"), std::string::npos) << one;
  // 34 pads, from --set: out of the key's range.
  const std::string many = errorOf([] {
    testing::configFromText(testSceneCatalog(), bdqRunYaml(0), {{"trainer.discretize_pads", "34"}});
  });
  EXPECT_NE(many.find("--set trainer.discretize_pads"), std::string::npos) << many;
  // BDQ on the Box without pads: refused, with the hint.
  const std::string box = errorOf([] { testing::configFromText(testSceneCatalog(), bdqRunYaml(0)); });
  EXPECT_NE(box.find("algorithm 'bdq' cannot act in scene 'counting'"), std::string::npos) << box;
  EXPECT_NE(box.find("trainer.discretize_pads"), std::string::npos) << box;
}

TEST(DiscretizedRun, BdqSessionTrainsResumesAndRestores) {
  ScratchDir dir;
  const RunConfig config = testing::configFromText(testSceneCatalog(), bdqRunYaml(5));
  {
    Session session(testSceneCatalog(), config, dir / "run");
    session.start();
    session.wait();
    ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
    EXPECT_EQ(session.state().steps, 160);
    EXPECT_GT(session.state().updates, 0);
  }
  auto resumed = Session::resumeRun(testSceneCatalog(), dir / "run", {{"trainer.steps", "240", "--steps"}});
  resumed->start();
  resumed->wait();
  ASSERT_EQ(resumed->state().status, RunStatus::Finished) << resumed->state().error;
  EXPECT_EQ(resumed->state().steps, 240);
  const RestoredRun run = restoreRun(testSceneCatalog(), dir / "run");
  EXPECT_EQ(run.config.trainer.number("discretize_pads"), 5);
  ASSERT_EQ(run.learners.size(), 1u);
}

}  // namespace
}  // namespace dojo::core
