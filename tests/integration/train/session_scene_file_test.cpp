// Runs of scenes built from a scene file keep a copy of it (scene.yaml) and name the original in
// summary.json; runs without one write neither.
#include <gtest/gtest.h>

#include "core/train/checkpoint.h"
#include "core/train/restored_run.h"
#include "core/train/run_fork.h"
#include "core/train/session.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;

void runToEnd(const RunConfig& config, const std::filesystem::path& dir) {
  Session session(testing::catalog(), config, dir);
  session.start();
  session.wait();
  ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
}

TEST(SessionSceneFile, TheRunFolderHoldsACopyOfTheSceneFile) {
  ScratchDir dir;
  // A scene file outside the resources, with a comment that only an exact copy keeps.
  const auto sceneFile = dir / "my_scene.yaml";
  const std::string text =
      readWholeFile(std::string(DOJO_SOURCE_DIR) + "/resources/scenes/bimanual_reach.yaml") + "# my copy\n";
  writeFileAtomically(sceneFile, text);
  const RunConfig config = testing::configFromText(
      testing::catalog(),
      "scene:\n  id: bimanual_reach\n  params: {scene_file: '" + sceneFile.string() +
          "', action_substeps: 4}\n"
          "algorithm:\n  id: cacla\n"
          "trainer:\n  seed: 3\n  steps: 300\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n");
  runToEnd(config, dir / "run");
  EXPECT_EQ(readWholeFile(dir / "run" / "scene.yaml"), text);
  const std::string summary = readWholeFile(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"scene_file\":\"" + sceneFile.string() + "\""), std::string::npos) << summary;
}

TEST(SessionSceneFile, AResumedRunBuildsFromItsCopyWhenTheOriginalIsGone) {
  ScratchDir dir;
  const auto sceneFile = dir / "my_scene.yaml";
  writeFileAtomically(sceneFile, readWholeFile(std::string(DOJO_SOURCE_DIR) + "/resources/scenes/bimanual_reach.yaml"));
  const RunConfig config = testing::configFromText(
      testing::catalog(),
      "scene:\n  id: bimanual_reach\n  params: {scene_file: '" + sceneFile.string() +
          "', action_substeps: 4}\n"
          "algorithm:\n  id: cacla\n"
          "trainer:\n  seed: 3\n  steps: 300\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 150\n  log_every: 0\n");
  runToEnd(config, dir / "run");
  // The original goes away; the run folder alone continues the run.
  std::filesystem::remove(sceneFile);
  std::unique_ptr<Session> resumed =
      Session::resumeRun(testing::catalog(), dir / "run", {{"trainer.steps", "600", "--steps"}});
  resumed->start();
  resumed->wait();
  EXPECT_EQ(resumed->state().status, RunStatus::Finished) << resumed->state().error;
  EXPECT_EQ(resumed->state().steps, 600);
  const std::string summary = readWholeFile(dir / "run" / "summary.json");
  const std::string copy = std::filesystem::absolute(dir / "run" / "scene.yaml").lexically_normal().string();
  EXPECT_NE(summary.find("\"scene_file\":\"" + copy + "\""), std::string::npos) << summary;

  // Forks and evaluations of its checkpoints read the copy too.
  const auto checkpoint =
      RunDirectory(dir / "run").stepCheckpoints().back().second;  // the oldest: stored before the resume
  ASSERT_NE(readCheckpoint(checkpoint).configYaml.find(sceneFile.string()), std::string::npos);  // names the gone file
  const RunConfig forkConfig = checkpointConfig(testing::catalog(), checkpoint);
  EXPECT_EQ(std::get<std::string>(forkConfig.scene.value("scene_file")), copy);
  std::unique_ptr<Session> fork = forkRun(testing::catalog(), dir / "run", checkpoint, forkConfig, dir / "fork");
  fork->start();
  fork->wait();
  EXPECT_EQ(fork->state().status, RunStatus::Finished) << fork->state().error;
  EXPECT_EQ(readWholeFile(dir / "fork" / "scene.yaml"), readWholeFile(dir / "run" / "scene.yaml"));
  EXPECT_NO_THROW(restoreCheckpoint(testing::catalog(), checkpoint));
}

TEST(SessionSceneFile, RunsWithoutASceneFileWriteNoCopy) {
  ScratchDir dir;
  runToEnd(testing::configFromText(testing::catalog(), testing::smallRunYaml(200)), dir / "run");
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "scene.yaml"));
  EXPECT_EQ(readWholeFile(dir / "run" / "summary.json").find("scene_file"), std::string::npos);
}

}  // namespace
}  // namespace dojo::core
