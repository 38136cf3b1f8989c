// The divergence guard: a live edit of the learning rate to 1e3 makes a real SGD learner diverge;
// the session pauses it, writes an error event naming the statistic and the step, keeps the last
// finite checkpoint as the newest one, and the run resumes from it.
#include "core/train/divergence_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/train/checkpoint.h"
#include "core/train/session.h"
#include "tests/core/train/sgd_test_learner.h"
#include "tests/core/train/test_scene_catalog.h"
#include "tests/core/train/train_test_support.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::waitUntil;

// The counting scene and the SGD test learner.
const Catalog& guardCatalog() {
  static const Catalog filled = [] {
    Catalog c;
    testing::registerCountingScene(c.scenes);
    testing::registerSgdTestLearner(c.algorithms);
    return c;
  }();
  return filled;
}

RunConfig sgdRun(double learningRate) {
  return testing::configFromText(guardCatalog(),
                                 "scene: {id: counting, params: {episode_length: 5}}\n"
                                 "algorithm: {id: sgd_test, params: {learning_rate: " +
                                     std::to_string(learningRate) +
                                     "}}\n"
                                     "trainer: {seed: 3, steps: 100000, n_envs: 2, eval_every: 0, "
                                     "checkpoint_every: 40, keep_checkpoints: 3, log_every: 0}\n");
}

// The weights a checkpoint holds, loaded into a fresh learner (so the file reads back whole).
Eigen::VectorXf checkpointWeights(const std::filesystem::path& path) {
  const CheckpointData data = readCheckpoint(path);
  BehaviourInfo behaviour;
  behaviour.observationSpace = Space::box(Eigen::VectorXf::Zero(2), Eigen::VectorXf::Ones(2));
  behaviour.actionSpace = Space::box(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1));
  testing::SgdTestLearner learner({}, behaviour, 0);
  BinaryReader in(data.algorithmStates.at(0), path.string());
  learner.load(in);
  return learner.weights();
}

TEST(DivergenceGuard, NamesTheFirstNonFiniteStatisticOrParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(firstNonFiniteStatistic({{"train/loss", 1.0}, {"train/n_updates", 3.0}}));
  const auto found = firstNonFiniteStatistic({{"train/loss", 1.0}, {"train/value_loss", -inf}, {"train/x", nan}});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->statistic, "train/value_loss");
  EXPECT_EQ(found->valueText(), "-inf");

  BehaviourInfo behaviour;
  behaviour.observationSpace = Space::box(Eigen::VectorXf::Zero(3), Eigen::VectorXf::Ones(3));
  behaviour.actionSpace = Space::box(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1));
  testing::SgdTestLearner learner({}, behaviour, 0);
  EXPECT_FALSE(firstNonFiniteParameter(learner));
  // Huge but finite weights are not a divergence; one NaN is.
  const_cast<Eigen::VectorXf&>(learner.weights()) << 3e38f, 3e38f, 3e38f;
  EXPECT_FALSE(firstNonFiniteParameter(learner));
  const_cast<Eigen::VectorXf&>(learner.weights())[1] = std::numeric_limits<float>::quiet_NaN();
  const auto bad = firstNonFiniteParameter(learner);
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->statistic, "parameters/weights");
  EXPECT_EQ(bad->valueText(), "nan");
}

TEST(DivergenceGuard, ALearningRateOf1e3PausesWithAnErrorEventAndKeepsTheLastFiniteCheckpoint) {
  ScratchDir dir;
  const auto run = dir / "run";
  {
    Session session(guardCatalog(), sgdRun(0.01), run);
    session.start(true);
    // 20 env steps of 2 agents: a finite checkpoint at step 40 (the next is due at 80).
    session.step(20);
    ASSERT_TRUE(waitUntil([&] {
      const SessionState s = session.state();
      return s.steps == 40 && s.phase == SessionState::Phase::Paused;
    }));
    ASSERT_TRUE(std::filesystem::exists(run / "checkpoints" / "step_40.ckpt"));

    // The live edit that blows the weights up, then training on.
    session.submit("algorithm", "learning_rate", "1000");
    session.resume();
    ASSERT_TRUE(waitUntil([&] { return session.state().diverged; }));
    ASSERT_TRUE(waitUntil([&] { return session.state().phase == SessionState::Phase::Paused; }));
    const SessionState paused = session.state();
    EXPECT_TRUE(paused.divergedStatistic == "train/loss" || paused.divergedStatistic == "train/grad_norm" ||
                paused.divergedStatistic == "parameters/weights")
        << paused.divergedStatistic;
    EXPECT_LT(paused.steps, 80);
    EXPECT_EQ(paused.lastGoodCheckpoint, "checkpoints/step_40.ckpt");

    // Resume and step are ignored: the learner stays where it diverged.
    session.resume();
    session.step(5);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(session.state().steps, paused.steps);
    EXPECT_EQ(session.state().phase, SessionState::Phase::Paused);

    // The error event names the statistic, its value, the step and the checkpoint to fork from.
    const auto events = testing::readLines(run / "events.jsonl");
    std::string error;
    for (const auto& line : events)
      if (line.find("\"type\":\"error\"") != std::string::npos) error = line;
    ASSERT_FALSE(error.empty());
    EXPECT_NE(error.find("\"step\":" + std::to_string(paused.steps)), std::string::npos) << error;
    EXPECT_NE(error.find("\"reason\":\"diverged\""), std::string::npos) << error;
    EXPECT_NE(error.find("\"statistic\":\"" + paused.divergedStatistic + "\""), std::string::npos) << error;
    EXPECT_NE(error.find("\"last_good_checkpoint\":\"" + paused.lastGoodCheckpoint + "\""), std::string::npos) << error;

    // Stop: failed, and no checkpoint of the non-finite weights.
    session.stop();
    session.wait();
    EXPECT_EQ(session.state().status, RunStatus::Failed);
    EXPECT_NE(session.state().error.find(paused.divergedStatistic), std::string::npos) << session.state().error;
  }
  const std::string summary = readWholeFile(run / "summary.json");
  EXPECT_NE(summary.find("\"status\":\"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"divergence\":{\"statistic\":"), std::string::npos) << summary;

  // Every checkpoint left is finite and loads; the newest is the last good one.
  const RunDirectory directory(run);
  const auto checkpoints = directory.stepCheckpoints();
  ASSERT_FALSE(checkpoints.empty());
  for (const auto& [step, path] : checkpoints) EXPECT_TRUE(checkpointWeights(path).allFinite()) << path;
  const long long newest = checkpoints.front().first;
  EXPECT_EQ(newest, 40);

  // The run resumes from it with the learning rate it was saved with, and trains on finitely.
  const auto resumed = Session::resumeRun(guardCatalog(), run);
  resumed->start(true);
  resumed->step(10);
  ASSERT_TRUE(waitUntil([&] {
    const SessionState s = resumed->state();
    return s.steps == newest + 20 && s.phase == SessionState::Phase::Paused;
  }));
  EXPECT_FALSE(resumed->state().diverged);
}

}  // namespace
}  // namespace dojo::core
