// Session: commands from another thread, live edits at safe points, determinism, exact resume.
#include "core/train/session.h"

#include <gtest/gtest.h>

#include "core/train/checkpoint.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::waitUntil;
using testing::withoutWallTime;

// Runs a config to completion in `dir`.
void runToEnd(const RunConfig& config, const std::filesystem::path& dir) {
  Session session(testing::catalog(), config, dir);
  session.start();
  session.wait();
  ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
}

std::string allEvents(const std::filesystem::path& dir) { return readWholeFile(dir / "events.jsonl"); }

void expectSameRows(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"metrics.csv", "train.csv", "eval.csv"}) {
    const auto rowsA = withoutWallTime(a / file);
    const auto rowsB = withoutWallTime(b / file);
    EXPECT_GT(rowsA.size(), 1u) << file;
    EXPECT_EQ(rowsA, rowsB) << file;
  }
}

TEST(Session, WritesTheRunFolder) {
  ScratchDir dir;
  runToEnd(testing::configFromText(testing::catalog(), testing::smallRunYaml()), dir / "run");
  const auto metrics = testing::readLines(dir / "run" / "metrics.csv");
  ASSERT_GT(metrics.size(), 2u);
  EXPECT_EQ(metrics.front(), "step,episode,behaviour,agent,return,length,wall_time,reward/alive");
  EXPECT_EQ(testing::readLines(dir / "run" / "train.csv").front().rfind("step,update,behaviour,wall_time,", 0), 0u);
  EXPECT_EQ(testing::readLines(dir / "run" / "eval.csv").front(), "step,mean_return,std_return,mean_length");
  EXPECT_EQ(testing::readLines(dir / "run" / "eval.csv").size(), 4u);  // header + steps 400, 800, 1200
  const std::string summary = readWholeFile(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"status\":\"finished\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"steps\":1200"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"best_eval\":{"), std::string::npos) << summary;
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "checkpoints" / "step_1200.ckpt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "checkpoints" / "best.ckpt"));
  const RunConfig written = testing::configFromText(testing::catalog(), readWholeFile(dir / "run" / "config.yaml"));
  EXPECT_EQ(written.trainerConfig().steps, 1200);
  EXPECT_THROW(
      Session(testing::catalog(), testing::configFromText(testing::catalog(), testing::smallRunYaml()), dir / "run"),
      InputError);  // not empty
}

TEST(Session, SameSeedAndConfigGiveIdenticalFiles) {
  ScratchDir dir;
  const RunConfig config = testing::configFromText(testing::catalog(), testing::smallRunYaml());
  runToEnd(config, dir / "a");
  runToEnd(config, dir / "b");
  expectSameRows(dir / "a", dir / "b");
  RunConfig other = config;
  other.trainer.set("seed", 8LL);
  runToEnd(other, dir / "c");
  EXPECT_NE(withoutWallTime(dir / "a" / "metrics.csv"), withoutWallTime(dir / "c" / "metrics.csv"));
}

TEST(Session, EvaluationNeverPerturbsTraining) {
  ScratchDir dir;
  const RunConfig withEval =
      testing::configFromText(testing::catalog(), testing::smallRunYaml(1200, "  eval_every: 100\n"));
  const RunConfig withoutEval =
      testing::configFromText(testing::catalog(), testing::smallRunYaml(1200, "  eval_every: 0\n"));
  runToEnd(withEval, dir / "a");
  runToEnd(withoutEval, dir / "b");
  EXPECT_EQ(withoutWallTime(dir / "a" / "metrics.csv"), withoutWallTime(dir / "b" / "metrics.csv"));
  EXPECT_EQ(withoutWallTime(dir / "a" / "train.csv"), withoutWallTime(dir / "b" / "train.csv"));
  EXPECT_EQ(testing::readLines(dir / "a" / "eval.csv").size(), 13u);
}

TEST(Session, PauseStepResumeAndStopFromAnotherThread) {
  ScratchDir dir;
  Session session(testing::catalog(), testing::configFromText(testing::catalog(), testing::smallRunYaml(100000000)),
                  dir / "run");
  session.start(/*paused=*/true);
  EXPECT_EQ(session.state().steps, 0);

  // Three vectorized steps of two agents each, then paused again.
  session.step(3);
  ASSERT_TRUE(waitUntil([&] {
    auto s = session.state();
    return s.steps == 6 && s.phase == SessionState::Phase::Paused;
  }));

  // Until the first update (a rollout of 32 steps per agent), then paused.
  session.stepUpdate();
  ASSERT_TRUE(waitUntil([&] {
    auto s = session.state();
    return s.updates == 1 && s.phase == SessionState::Phase::Paused;
  }));
  EXPECT_EQ(session.state().steps, 64);

  // Free running, then a pause that really holds.
  session.resume();
  ASSERT_TRUE(waitUntil([&] { return session.state().steps > 200; }));
  session.pause();
  ASSERT_TRUE(waitUntil([&] { return session.state().phase == SessionState::Phase::Paused; }));
  const long long held = session.state().steps;
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(session.state().steps, held);

  session.stop();
  session.wait();
  const SessionState end = session.state();
  EXPECT_EQ(end.phase, SessionState::Phase::Finished);
  EXPECT_EQ(end.status, RunStatus::Interrupted);
  const std::string events = allEvents(dir / "run");
  EXPECT_NE(events.find("\"type\":\"resume\""), std::string::npos) << events;
  EXPECT_NE(events.find("\"type\":\"pause\""), std::string::npos) << events;
  EXPECT_NE(events.find("{\"step\":" + std::to_string(held) + ",\"type\":\"stop\""), std::string::npos) << events;
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "checkpoints" / ("step_" + std::to_string(held) + ".ckpt")));
  EXPECT_NE(readWholeFile(dir / "run" / "summary.json").find("\"status\":\"interrupted\""), std::string::npos);
}

TEST(Session, LiveEditsApplyAtTheNextSafePointAndAreRecorded) {
  ScratchDir dir;
  Session session(testing::catalog(), testing::configFromText(testing::catalog(), testing::smallRunYaml(100000)),
                  dir / "run");
  session.start(true);
  session.step(2);
  ASSERT_TRUE(waitUntil([&] {
    auto s = session.state();
    return s.steps == 4 && s.phase == SessionState::Phase::Paused;
  }));

  // Validated at once: Restart keys, unknown keys and bad values are refused.
  EXPECT_THROW(session.submit("trainer", "n_envs", "4"), InputError);
  try {
    session.submit("algorithm", "n_steps", "64");
    FAIL() << "restart key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("algorithm.n_steps: is a restart parameter"), std::string::npos) << e.what();
  }
  EXPECT_THROW(session.submit("algorithm", "lerning_rate", "0.1"), InputError);
  EXPECT_THROW(session.submit("algorithm", "learning_rate", "-1"), InputError);
  EXPECT_THROW(session.submit("nonsense", "x", "1"), InputError);

  // Accepted edits take effect at the safe point after step 4.
  session.submit("algorithm", "learning_rate", "0.0005");
  session.submit("reward", "alive", "2.0");
  session.submit("scene", "max_episode_steps", "30");
  session.step(1);
  ASSERT_TRUE(waitUntil([&] { return session.state().steps == 6; }));
  session.resume();
  ASSERT_TRUE(waitUntil([&] { return session.state().episodes >= 12; }));
  session.stop();
  session.wait();

  const std::string events = allEvents(dir / "run");
  EXPECT_NE(events.find("{\"step\":4,\"type\":\"param\",\"section\":\"algorithm\",\"key\":\"learning_rate\",\"old\":0."
                        "001,\"new\":0.0005,"),
            std::string::npos)
      << events;
  EXPECT_NE(events.find("{\"step\":4,\"type\":\"param\",\"section\":\"reward\",\"key\":\"alive\",\"old\":1,\"new\":2,"),
            std::string::npos)
      << events;
  EXPECT_NE(events.find("\"section\":\"scene\",\"key\":\"max_episode_steps\",\"old\":60,\"new\":30"),
            std::string::npos);

  // Episodes started after the edits pay 2 per step and last at most 30 steps.
  const auto rows = testing::readLines(dir / "run" / "metrics.csv");
  const std::string& last = rows.back();
  std::vector<std::string> cells;
  std::stringstream ss(last);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  ASSERT_GE(cells.size(), 6u);
  EXPECT_DOUBLE_EQ(std::stod(cells[4]), 2.0 * std::stod(cells[5]));
  EXPECT_LE(std::stoll(cells[5]), 30);

  // The final checkpoint carries the edited config.
  const auto checkpoints = RunDirectory(dir / "run").stepCheckpoints();
  ASSERT_FALSE(checkpoints.empty());
  const RunConfig stored =
      testing::configFromText(testing::catalog(), readCheckpoint(checkpoints.front().second).configYaml);
  EXPECT_DOUBLE_EQ(stored.algorithm.number("learning_rate"), 0.0005);
  EXPECT_DOUBLE_EQ(stored.reward.number("alive"), 2.0);
}

TEST(Session, ResumeAfterStopEqualsAnUninterruptedRun) {
  ScratchDir dir;
  const RunConfig config = testing::configFromText(testing::catalog(), testing::smallRunYaml());
  runToEnd(config, dir / "full");
  {
    Session session(testing::catalog(), config, dir / "cut");
    session.start(true);
    session.step(350);  // 700 steps: between two periodic checkpoints
    ASSERT_TRUE(waitUntil([&] {
      auto s = session.state();
      return s.steps == 700 && s.phase == SessionState::Phase::Paused;
    }));
    session.stop();
    session.wait();
  }
  auto resumed = Session::resumeRun(testing::catalog(), dir / "cut");
  resumed->start();
  resumed->wait();
  EXPECT_EQ(resumed->state().status, RunStatus::Finished);
  expectSameRows(dir / "full", dir / "cut");
  EXPECT_NE(
      allEvents(dir / "cut").find("\"type\":\"resume_from_checkpoint\",\"checkpoint\":\"checkpoints/step_700.ckpt\""),
      std::string::npos);
}

TEST(Session, ResumeAfterACrashDropsTornLinesAndSkipsACorruptCheckpoint) {
  ScratchDir dir;
  const RunConfig config = testing::configFromText(testing::catalog(), testing::smallRunYaml());
  runToEnd(config, dir / "full");
  runToEnd(config, dir / "crash");

  // Fake a crash after step 1200's checkpoint started: it is corrupt, and the logs end in torn lines.
  const auto crash = dir / "crash";
  std::string bytes = readWholeFile(crash / "checkpoints" / "step_1200.ckpt");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  writeFileAtomically(crash / "checkpoints" / "step_1200.ckpt", bytes);
  for (const char* file : {"metrics.csv", "train.csv", "events.jsonl"}) {
    std::FILE* f = std::fopen((crash / file).c_str(), "ab");
    std::fputs("1300,99,ag", f);
    std::fclose(f);
  }

  auto resumed = Session::resumeRun(testing::catalog(), crash);
  resumed->start();
  resumed->wait();
  EXPECT_EQ(resumed->state().status, RunStatus::Finished);
  expectSameRows(dir / "full", crash);
  EXPECT_NE(allEvents(crash).find("\"checkpoint\":\"checkpoints/step_800.ckpt\""), std::string::npos);
  for (const auto& line : testing::readLines(crash / "events.jsonl")) EXPECT_EQ(line.front(), '{') << line;
}

TEST(Session, ResumeCanExtendTheRun) {
  ScratchDir dir;
  runToEnd(testing::configFromText(testing::catalog(), testing::smallRunYaml(800)), dir / "a");
  runToEnd(testing::configFromText(testing::catalog(), testing::smallRunYaml(1200)), dir / "b");
  auto resumed = Session::resumeRun(testing::catalog(), dir / "a", {{"trainer.steps", "1200", "--steps"}});
  resumed->start();
  resumed->wait();
  EXPECT_EQ(resumed->state().steps, 1200);
  EXPECT_EQ(withoutWallTime(dir / "a" / "metrics.csv").size(), withoutWallTime(dir / "b" / "metrics.csv").size());
  EXPECT_THROW(Session::resumeRun(testing::catalog(), dir / "a", {{"trainer.steps", "zero", "--steps"}}), InputError);
  EXPECT_THROW(Session::resumeRun(testing::catalog(), dir / "missing"), InputError);
}

}  // namespace
}  // namespace dojo::core
