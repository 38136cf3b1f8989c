// core/train with a test-only catalog: configs resolve, sessions train, resume and restore, and
// unknown ids are refused, with no scene of scenes/ linked into this executable.
#include "core/train/catalog.h"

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

// A PPO run on the counting scene, small enough for a fraction of a second.
std::string countingRunYaml(long long steps) {
  return "scene:\n  id: counting\n  params: {episode_length: 5}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 16, batch_size: 16, n_epochs: 1}\n"
         "trainer:\n  seed: 3\n  steps: " +
         std::to_string(steps) +
         "\n  n_envs: 2\n  eval_every: 0\n  checkpoint_every: 64\n  log_every: 0\n"
         "  record_best: false\n  record_latest: false\n";
}

// The message of the InputError `f` throws, or "" when it throws none.
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CoreCatalog, ResolvesARunOfItsTestScene) {
  const RunConfig config = testing::configFromText(testSceneCatalog(), countingRunYaml(128));
  EXPECT_EQ(config.sceneId, "counting");
  EXPECT_EQ(config.algorithmId, "ppo");
  EXPECT_EQ(config.scene.number("episode_length"), 5);
  EXPECT_TRUE(config.reward.has("action"));
  EXPECT_TRUE(config.reward.has("one"));
  // The scene's default algorithm is taken when none is given.
  EXPECT_EQ(testing::configFromText(testSceneCatalog(), "scene: {id: counting}\n").algorithmId, "ppo");
}

TEST(CoreCatalog, UnknownIdsNameTheCatalogsEntries) {
  const std::string scene = errorOf([] { testing::configFromText(testSceneCatalog(), "scene: {id: countng}\n"); });
  EXPECT_NE(scene.find("unknown scene 'countng' (did you mean 'counting'?); known: counting"), std::string::npos)
      << scene;
  const std::string algo =
      errorOf([] { testing::configFromText(testSceneCatalog(), "scene: {id: counting}\nalgorithm: {id: ppx}\n"); });
  EXPECT_NE(algo.find("unknown algorithm 'ppx'"), std::string::npos) << algo;
  // An empty catalog knows nothing.
  const Catalog empty;
  EXPECT_NE(errorOf([&] { empty.scene("counting"); }).find("unknown scene 'counting'"), std::string::npos);
}

TEST(CoreCatalog, SessionTrainsResumesAndRestoresWithTheTestScene) {
  ScratchDir dir;
  const RunConfig config = testing::configFromText(testSceneCatalog(), countingRunYaml(128));
  {
    Session session(testSceneCatalog(), config, dir / "run");
    session.start();
    session.wait();
    ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
    EXPECT_EQ(session.state().steps, 128);
  }
  // A finished run continues with more steps, from the same catalog.
  auto resumed = Session::resumeRun(testSceneCatalog(), dir / "run", {{"trainer.steps", "192", "--steps"}});
  resumed->start();
  resumed->wait();
  ASSERT_EQ(resumed->state().status, RunStatus::Finished) << resumed->state().error;
  EXPECT_EQ(resumed->state().steps, 192);

  // The run comes back for evaluation: one learner for the one behaviour, and a fresh env.
  const RestoredRun run = restoreRun(testSceneCatalog(), dir / "run");
  EXPECT_EQ(run.config.sceneId, "counting");
  ASSERT_EQ(run.learners.size(), 1u);
  EXPECT_EQ(makeRunEnv(testSceneCatalog(), run.config)->numBehaviours(), 1);
}

}  // namespace
}  // namespace dojo::core
