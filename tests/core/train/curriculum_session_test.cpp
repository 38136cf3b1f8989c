// The curriculum in a Session on the curriculum_counting test scene: advances logged as events and
// as the curriculum_level column, evaluation at λ = 1, live edits of level, threshold and window at
// the safe point, and a resume that continues the same λ trajectory and rows exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "core/base/atomic_file.h"
#include "core/train/checkpoint.h"
#include "core/train/run_fork.h"
#include "core/train/session.h"
#include "tests/core/train/test_scene_catalog.h"
#include "tests/core/train/train_test_support.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::testSceneCatalog;
using testing::waitUntil;
using testing::withoutWallTime;

// PPO on curriculum_counting (4-step episodes, 2 agents), by default with a window of 20 episodes,
// 4 curriculum steps and the threshold 0.7.
std::string curriculumRunYaml(long long steps, int window = 20, int curriculumSteps = 4, double threshold = 0.7) {
  return "scene:\n  id: curriculum_counting\n  params: {episode_length: 4}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 16, batch_size: 16, n_epochs: 1}\n"
         "trainer:\n  seed: 3\n  steps: " +
         std::to_string(steps) +
         "\n  n_envs: 2\n  eval_every: 1000\n  eval_episodes: 4\n  checkpoint_every: 1000\n"
         "  keep_checkpoints: 10\n  log_every: 0\n  record_best: false\n  record_latest: false\n"
         "  curriculum.enabled: true\n  curriculum.window: " +
         std::to_string(window) + "\n  curriculum.steps: " + std::to_string(curriculumSteps) +
         "\n  curriculum.threshold: " + std::to_string(threshold) + "\n";
}

RunConfig curriculumConfig(long long steps, int window = 20, int curriculumSteps = 4, double threshold = 0.7) {
  return testing::configFromText(testSceneCatalog(), curriculumRunYaml(steps, window, curriculumSteps, threshold));
}

void runToEnd(const RunConfig& config, const std::filesystem::path& dir) {
  Session session(testSceneCatalog(), config, dir);
  session.start();
  session.wait();
  ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
}

// A numeric or string field of a one-line JSON object ("" when absent).
std::string field(const std::string& json, const std::string& name) {
  const std::regex pattern("\"" + name + "\":(\"[^\"]*\"|[^,}]*)");
  std::smatch match;
  return std::regex_search(json, match, pattern) ? match[1].str() : std::string();
}
double number(const std::string& json, const std::string& name) { return std::stod(field(json, name)); }

// The events.jsonl lines of one type, wall_time removed (the only field allowed to differ).
std::vector<std::string> eventsOfType(const std::filesystem::path& run, const std::string& type) {
  std::vector<std::string> out;
  for (const std::string& line : testing::readLines(run / "events.jsonl"))
    if (field(line, "type") == "\"" + type + "\"")
      out.push_back(std::regex_replace(line, std::regex(",\"wall_time\":[^}]*"), ""));
  return out;
}

// Column `name` of metrics.csv as numbers.
std::vector<double> metricsColumn(const std::filesystem::path& run, const std::string& name) {
  const auto lines = testing::readLines(run / "metrics.csv");
  std::vector<std::string> header;
  std::stringstream hs(lines.at(0));
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto column = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  std::vector<double> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::stringstream ls(lines[i]);
    std::string cell;
    for (std::size_t c = 0; c <= column && std::getline(ls, cell, ','); ++c) {
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

TEST(CurriculumSession, AdvancesLogsEventsAndEvaluatesAtLevelOne) {
  ScratchDir dir;
  runToEnd(curriculumConfig(4000), dir / "run");
  const auto run = dir / "run";

  // metrics.csv: the level column after success; the first episodes ran at λ = 0 (difficulty 0, 1 item).
  EXPECT_EQ(testing::readLines(run / "metrics.csv").front(),
            "step,episode,behaviour,agent,return,length,success,curriculum_level,wall_time,reward/difficulty,"
            "reward/items,reward/action");
  const std::vector<double> levels = metricsColumn(run, "curriculum_level");
  const std::vector<double> returns = metricsColumn(run, "return");
  ASSERT_EQ(levels.size(), 1000u);
  EXPECT_DOUBLE_EQ(returns.front(), 4 * (0.0 + 0.1 * 1));
  EXPECT_EQ(levels.front(), 0.0);
  for (std::size_t i = 1; i < levels.size(); ++i) EXPECT_GE(levels[i], levels[i - 1]) << i;

  // Advances: λ = 0 succeeds always, so the first full window (20 episodes) advances by 1/4; each
  // advance clears the window, so the next is at least 20 episodes later; the last one set the final level.
  const auto advances = eventsOfType(run, "curriculum");
  ASSERT_GE(advances.size(), 2u);
  EXPECT_EQ(advances.front(),
            "{\"step\":" + field(advances.front(), "step") +
                ",\"type\":\"curriculum\",\"reason\":\"advance\",\"episode\":20,\"old\":0,\"new\":0.25,"
                "\"success_rate\":1,\"window_episodes\":20}");
  for (std::size_t i = 0; i < advances.size(); ++i) {
    EXPECT_EQ(field(advances[i], "reason"), "\"advance\"");
    EXPECT_DOUBLE_EQ(number(advances[i], "new"), number(advances[i], "old") + 0.25);
    EXPECT_GT(number(advances[i], "success_rate"), 0.7);
    if (i > 0) {
      EXPECT_GE(number(advances[i], "episode"), number(advances[i - 1], "episode") + 20);
    }
    // The episode that caused it is logged at the new level, the one before at the old.
    const auto episode = static_cast<std::size_t>(number(advances[i], "episode"));
    EXPECT_DOUBLE_EQ(levels[episode - 1], number(advances[i], "new"));
    EXPECT_DOUBLE_EQ(levels[episode - 2], number(advances[i], "old"));
  }
  EXPECT_DOUBLE_EQ(levels.back(), number(advances.back(), "new"));
  EXPECT_LT(levels.back(), 1.0);  // success 1 − 0.8λ falls to ≤ 0.6 at λ = 0.5: it stalls below 1

  // Evaluation runs the full task (λ = 1: difficulty 1, 5 items) although training did not reach it.
  const auto eval = testing::readLines(run / "eval.csv");
  ASSERT_EQ(eval.size(), 5u);
  for (std::size_t i = 1; i < eval.size(); ++i) EXPECT_EQ(eval[i].substr(eval[i].find(',') + 1, 2), "6,") << eval[i];
  EXPECT_NE(readWholeFile(run / "summary.json").find("\"curriculum_level\":" + field(advances.back(), "new")),
            std::string::npos);
  EXPECT_FALSE(readCheckpoint(run / "checkpoints" / "step_4000.ckpt").curriculumState.empty());
}

TEST(CurriculumSession, ResumeContinuesTheSameLevelsAndRows) {
  // Windows of 100 episodes, steps of 1/8, threshold 0.55: advances keep coming until λ = 0.625,
  // so the ones after the cut depend on the window contents the checkpoint stored.
  ScratchDir dir;
  const RunConfig config = curriculumConfig(4000, 100, 8, 0.55);
  runToEnd(config, dir / "full");
  const auto advances = eventsOfType(dir / "full", "curriculum");
  // (A window is 100 episodes = 400 steps: an advance within 400 steps of a resume point needs the
  // stored window; later ones would see the same sliding window anyway.)
  const auto advancesBetween = [&](double from, double to) {
    return std::count_if(advances.begin(), advances.end(), [&](const std::string& line) {
      return number(line, "step") > from && number(line, "step") <= to;
    });
  };
  ASSERT_GE(advances.size(), 5u);
  ASSERT_GE(advancesBetween(1500, 1900), 1);
  ASSERT_GE(advancesBetween(1000, 1400), 1);
  {
    // Stop mid-window between two periodic checkpoints (the stop writes step_1500.ckpt).
    Session session(testSceneCatalog(), config, dir / "cut");
    session.start(true);
    session.step(750);
    ASSERT_TRUE(waitUntil([&] {
      const auto s = session.state();
      return s.steps == 1500 && s.phase == SessionState::Phase::Paused;
    }));
    EXPECT_TRUE(session.state().curriculumEnabled);
    session.stop();
    session.wait();
  }
  auto resumed = Session::resumeRun(testSceneCatalog(), dir / "cut");
  resumed->start();
  resumed->wait();
  ASSERT_EQ(resumed->state().status, RunStatus::Finished) << resumed->state().error;
  for (const char* file : {"metrics.csv", "train.csv", "eval.csv"})
    EXPECT_EQ(withoutWallTime(dir / "full" / file), withoutWallTime(dir / "cut" / file)) << file;
  EXPECT_EQ(eventsOfType(dir / "full", "curriculum"), eventsOfType(dir / "cut", "curriculum"));
  EXPECT_EQ(resumed->state().curriculumLevel, metricsColumn(dir / "full", "curriculum_level").back());

  // Resuming from the older periodic checkpoint (step 1000) gives the same rows again.
  for (const char* later : {"step_1500.ckpt", "step_2000.ckpt", "step_3000.ckpt", "step_4000.ckpt"})
    std::filesystem::remove(dir / "cut" / "checkpoints" / later);
  auto again = Session::resumeRun(testSceneCatalog(), dir / "cut");
  again->start();
  again->wait();
  for (const char* file : {"metrics.csv", "train.csv", "eval.csv"})
    EXPECT_EQ(withoutWallTime(dir / "full" / file), withoutWallTime(dir / "cut" / file)) << file;
  EXPECT_EQ(eventsOfType(dir / "full", "curriculum"), eventsOfType(dir / "cut", "curriculum"));
}

TEST(CurriculumSession, ForksContinueTheParentsLevelsOrTakeAnEditedLevel) {
  // The parent as in the resume test; forks from its step_1000 checkpoint.
  ScratchDir dir;
  runToEnd(curriculumConfig(4000, 100, 8, 0.55), dir / "parent");
  const auto checkpoint = dir / "parent" / "checkpoints" / "step_1000.ckpt";
  const RunConfig stored = testing::configFromText(testSceneCatalog(), readCheckpoint(checkpoint).configYaml);

  // Unchanged: the same rows and λ trajectory as the parent.
  auto same = forkRun(testSceneCatalog(), dir / "parent", checkpoint, stored, dir / "same");
  same->start();
  same->wait();
  ASSERT_EQ(same->state().status, RunStatus::Finished) << same->state().error;
  EXPECT_EQ(withoutWallTime(dir / "parent" / "metrics.csv"), withoutWallTime(dir / "same" / "metrics.csv"));
  EXPECT_EQ(eventsOfType(dir / "parent", "curriculum"), eventsOfType(dir / "same", "curriculum"));

  // With curriculum.level edited: the edit sets λ at the fork's first safe point.
  RunConfig edited = stored;
  edited.trainer.set("curriculum.level", 0.875);
  auto higher = forkRun(testSceneCatalog(), dir / "parent", checkpoint, edited, dir / "higher");
  higher->start();
  higher->wait();
  const auto events = eventsOfType(dir / "higher", "curriculum");
  const auto edit = std::find_if(events.begin(), events.end(),
                                 [](const std::string& line) { return field(line, "reason") == "\"edit\""; });
  ASSERT_NE(edit, events.end());
  EXPECT_EQ(field(*edit, "step"), "1000");
  EXPECT_EQ(number(*edit, "new"), 0.875);
  EXPECT_GE(metricsColumn(dir / "higher", "curriculum_level").back(), 0.875);
}

TEST(CurriculumSession, LiveEditsOfLevelThresholdAndWindowApplyAtTheSafePoint) {
  ScratchDir dir;
  Session session(testSceneCatalog(), curriculumConfig(100000), dir / "run");
  session.start(true);
  // Before the first step: λ = 0.75 and a threshold that can never be exceeded.
  session.submit("trainer", "curriculum.level", "0.75");
  session.submit("trainer", "curriculum.threshold", "1");
  EXPECT_THROW(session.submit("trainer", "curriculum.steps", "2"), InputError);    // Restart key
  EXPECT_THROW(session.submit("trainer", "curriculum.level", "1.5"), InputError);  // out of range
  session.step(200);                                                               // 400 steps: 100 episodes
  ASSERT_TRUE(
      waitUntil([&] { return session.state().steps == 400 && session.state().phase == SessionState::Phase::Paused; }));
  EXPECT_EQ(session.state().curriculumLevel, 0.75);

  // The param line, then the curriculum line of the edit.
  const auto edits = eventsOfType(dir / "run", "curriculum");
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits[0],
            "{\"step\":0,\"type\":\"curriculum\",\"reason\":\"edit\",\"episode\":0,\"old\":0,\"new\":0.75,"
            "\"success_rate\":0,\"window_episodes\":0}");
  const auto params = eventsOfType(dir / "run", "param");
  ASSERT_EQ(params.size(), 2u);
  EXPECT_EQ(field(params[0], "key"), "\"curriculum.level\"");
  EXPECT_EQ(field(params[1], "key"), "\"curriculum.threshold\"");

  // Every episode is logged at 0.75; each agent's first episode had begun at λ = 0, the rest run at
  // 0.75 (difficulty 0.75, round(1 + 3) = 4 items); no advance happened at threshold 1.
  const auto levels = metricsColumn(dir / "run", "curriculum_level");
  const auto returns = metricsColumn(dir / "run", "return");
  ASSERT_EQ(levels.size(), 100u);
  for (double level : levels) EXPECT_EQ(level, 0.75);
  EXPECT_DOUBLE_EQ(returns[0], 0.4);
  EXPECT_DOUBLE_EQ(returns[1], 0.4);
  for (std::size_t i = 2; i < returns.size(); ++i) EXPECT_DOUBLE_EQ(returns[i], 4 * (0.75 + 0.1 * 4)) << i;

  // A window of 5 at threshold 0: the window keeps its newest 5 flags, so the first episode after the
  // edit whose window holds a success advances (success 1 − 0.6 = 0.4 per episode).
  session.submit("trainer", "curriculum.window", "5");
  session.submit("trainer", "curriculum.threshold", "0");
  session.step(200);
  ASSERT_TRUE(
      waitUntil([&] { return session.state().steps == 800 && session.state().phase == SessionState::Phase::Paused; }));
  const auto after = eventsOfType(dir / "run", "curriculum");
  ASSERT_GE(after.size(), 2u);
  EXPECT_EQ(field(after[1], "reason"), "\"advance\"");
  EXPECT_EQ(field(after[1], "window_episodes"), "5");
  EXPECT_EQ(number(after[1], "old"), 0.75);
  EXPECT_EQ(number(after[1], "new"), 1.0);
  EXPECT_GT(number(after[1], "episode"), 100);
  EXPECT_EQ(session.state().curriculumLevel, 1.0);
  session.stop();
  session.wait();
}

TEST(CurriculumSession, RefusedForAScenewithoutACurriculumBeforeWritingAnything) {
  // A config switched on behind the resolver's back (as a stored config could be) is refused by the session.
  ScratchDir dir;
  RunConfig config = testing::configFromText(testSceneCatalog(), "scene: {id: counting}\ntrainer: {eval_every: 0}\n");
  config.trainer.set("curriculum.enabled", true);
  try {
    Session session(testSceneCatalog(), config, dir / "run");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trainer.curriculum.enabled"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("declares no curriculum"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  // Resolving the config already refuses it, naming the file's line or the --set that switched it on.
  try {
    testing::configFromText(testSceneCatalog(), "scene: {id: counting}\ntrainer:\n  curriculum.enabled: true\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:3:23: trainer.curriculum.enabled: scene 'counting' declares no "
                                         "curriculum parameters"),
              std::string::npos)
        << e.what();
  }
  try {
    testing::configFromText(testSceneCatalog(), "scene: {id: counting}\n", {{"curriculum.enabled", "true", "--set"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set curriculum.enabled: scene 'counting'"), std::string::npos) << e.what();
  }
  // The dotted keys work bare with --set too.
  const RunConfig bare =
      testing::configFromText(testSceneCatalog(), "scene: {id: curriculum_counting}\n",
                              {{"curriculum.window", "5", "--set"}, {"curriculum.enabled", "true", "--set"}});
  EXPECT_EQ(bare.trainerConfig().curriculum.window, 5);
  EXPECT_TRUE(bare.trainerConfig().curriculum.enabled);
  // Without `enabled` the scene runs at its configured parameters and metrics.csv has no level column.
  runToEnd(testing::configFromText(testSceneCatalog(),
                                   "scene: {id: curriculum_counting}\n"
                                   "trainer: {steps: 64, n_envs: 2, eval_every: 0, log_every: 0}\n"),
           dir / "plain");
  EXPECT_EQ(testing::readLines(dir / "plain" / "metrics.csv").front().find("curriculum_level"), std::string::npos);
  EXPECT_TRUE(eventsOfType(dir / "plain", "curriculum").empty());
}

}  // namespace
}  // namespace dojo::core
