// The maze scene: the file format and its errors, movement, the observation layout, the task
// battery, the continuing reset, determinism and snapshots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/base/input_error.h"
#include "scenes/maze/maze_env.h"
#include "tests/support/test_catalog.h"

namespace dojo::scenes {
namespace {

// A 6 × 6 maze: S top left, G top right, two more starts and goals below.
const char* kSmall =
    "######\n"
    "#S..G#\n"
    "#.##.#\n"
    "#s..g#\n"
    "#s..g#\n"
    "######\n";

enum Move { Up = 0, Down = 1, Left = 2, Right = 3 };

Eigen::VectorXf act(int a) { return Eigen::VectorXf::Constant(1, static_cast<float>(a)); }

core::InputError parseError(const std::string& text) {
  try {
    parseMaze(text, "bad.txt");
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return core::InputError({}, "none");
}

MazeEnv smallEnv(MazeConfig config = {}) { return MazeEnv(config, parseMaze(kSmall, "small")); }

TEST(MazeLayout, ParsesCellsStartsAndGoalsInReadingOrder) {
  const MazeLayout maze = parseMaze(kSmall, "small");
  EXPECT_EQ(maze.height, 6);
  EXPECT_EQ(maze.width, 6);
  EXPECT_TRUE(maze.isWall(0, 0));
  EXPECT_TRUE(maze.isWall(2, 2));
  EXPECT_FALSE(maze.isWall(1, 2));
  EXPECT_TRUE(maze.isWall(-1, 3));
  EXPECT_TRUE(maze.isWall(3, 6));
  EXPECT_EQ(maze.starts, (std::vector<MazeCell>{{1, 1}, {3, 1}, {4, 1}}));
  EXPECT_EQ(maze.goals, (std::vector<MazeCell>{{1, 4}, {3, 4}, {4, 4}}));
  EXPECT_EQ(maze.toText(), kSmall);
  EXPECT_EQ(mazeDistances(maze, {1, 1})[static_cast<std::size_t>(1 * 6 + 4)], 3);
}

TEST(MazeLayout, AcceptsCrLfAndTrailingBlankLines) {
  const MazeLayout maze = parseMaze("#S.G#\r\n#...#\r\n\n\n", "crlf");
  EXPECT_EQ(maze.height, 2);
  EXPECT_EQ(maze.width, 5);
}

TEST(MazeLayout, RefusesUnknownCharacterWithLineAndColumn) {
  const auto e = parseError("#####\n#S.G#\n#.x.#\n#####\n");
  EXPECT_EQ(e.where().file, "bad.txt");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_NE(std::string(e.what()).find("unknown character 'x'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad.txt:3:3"), std::string::npos) << e.what();
}

TEST(MazeLayout, RefusesRaggedRows) {
  const auto longer = parseError("#####\n#S.G#\n#....#\n");
  EXPECT_EQ(longer.where().line, 3);
  EXPECT_EQ(longer.where().column, 6);
  EXPECT_NE(std::string(longer.what()).find("ragged"), std::string::npos);
  const auto shorter = parseError("#####\n#S.G#\n###\n");
  EXPECT_EQ(shorter.where().line, 3);
  EXPECT_EQ(shorter.where().column, 4);
  const auto blank = parseError("#####\n\n#S.G#\n");
  EXPECT_EQ(blank.where().line, 2);
  EXPECT_EQ(blank.where().column, 1);
}

TEST(MazeLayout, RefusesMissingOrDuplicateStartAndGoal) {
  const auto noStart = parseError("#####\n#s.G#\n#####\n");
  EXPECT_NE(std::string(noStart.what()).find("no start"), std::string::npos);
  EXPECT_EQ(noStart.where().line, 2);
  EXPECT_EQ(noStart.where().column, 2);
  const auto noGoal = parseError("#####\n#S..#\n#####\n");
  EXPECT_NE(std::string(noGoal.what()).find("no goal"), std::string::npos);
  EXPECT_EQ(noGoal.where().line, 1);
  const auto twoStarts = parseError("#####\n#S.G#\n#S..#\n");
  EXPECT_EQ(twoStarts.where().line, 3);
  EXPECT_EQ(twoStarts.where().column, 2);
  const auto twoGoals = parseError("#####\n#S.G#\n#..G#\n");
  EXPECT_EQ(twoGoals.where().line, 3);
  EXPECT_EQ(twoGoals.where().column, 4);
  const auto empty = parseError("\n\n");
  EXPECT_EQ(empty.where().line, 1);
}

TEST(MazeLayout, RefusesUnreachableGoalsAndStarts) {
  const auto goal = parseError("#######\n#S.#.G#\n#######\n");
  EXPECT_EQ(goal.where().line, 2);
  EXPECT_EQ(goal.where().column, 6);
  EXPECT_NE(std::string(goal.what()).find("cannot be reached"), std::string::npos);
  const auto otherGoal = parseError("#######\n#S.G#g#\n#######\n");
  EXPECT_EQ(otherGoal.where().column, 6);
  const auto start = parseError("#######\n#S.G#s#\n#######\n");
  EXPECT_EQ(start.where().line, 2);
  EXPECT_EQ(start.where().column, 6);
  // Diagonal neighbours are not connected.
  const auto diagonal = parseError("###\n#S#\n##G\n");
  EXPECT_EQ(diagonal.where().line, 3);
}

TEST(MazeLayout, MissingFileNamesIt) {
  try {
    loadMazeFile("/no/such/maze.txt");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, "/no/such/maze.txt");
  }
}

TEST(MazeLayout, ShippedMazesParseWithThreeStartsAndGoals) {
  const std::filesystem::path dir = std::filesystem::path(DOJO_SOURCE_DIR) / "resources/mazes";
  int files = 0;
  for (const char* name : {"maze1.txt", "maze2.txt", "maze3.txt", "maze4.txt", "maze5.txt", "tuning.txt"}) {
    const MazeLayout maze = loadMazeFile((dir / name).string());
    EXPECT_EQ(maze.starts.size(), 3u) << name;
    EXPECT_EQ(maze.goals.size(), 3u) << name;
    EXPECT_GE(maze.height, 8) << name;
    EXPECT_LE(maze.width, 20) << name;
    ++files;
  }
  EXPECT_EQ(files, 6);
  // The built-in maze is the tuning maze.
  std::ifstream tuning(dir / "tuning.txt");
  std::stringstream text;
  text << tuning.rdbuf();
  EXPECT_EQ(text.str(), defaultMazeText());
}

TEST(MazeEnv, WallsBlockMovesAndTheObservationReadsTheNeighbourhood) {
  MazeEnv env = smallEnv({.frameStack = 1});
  Eigen::VectorXf obs;
  env.reset(1, obs);
  ASSERT_EQ(obs.size(), 8);
  // At S (1,1): walls up-left, up, up-right, left, down-right; free right and down; down-left wall.
  Eigen::VectorXf expected(8);
  expected << 1, 1, 1, 1, 0, 1, 0, 1;
  EXPECT_EQ(obs, expected);
  core::StepResult r;
  env.step(act(Up), r);
  EXPECT_EQ(env.robot(), (MazeCell{1, 1}));
  env.step(act(Left), r);
  EXPECT_EQ(env.robot(), (MazeCell{1, 1}));
  env.step(act(Right), r);
  EXPECT_EQ(env.robot(), (MazeCell{1, 2}));
  env.step(act(Down), r);
  EXPECT_EQ(env.robot(), (MazeCell{1, 2}));
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.reward, 0.0);
}

TEST(MazeEnv, BlockedIndexMatchesMovesEverywhere) {
  // For every free cell and action: the move fails exactly when obs[kBlockedIndex[a]] is 1.
  const MazeLayout layout = parseMaze(defaultMazeText(), "tuning");
  MazeEnv env({.frameStack = 2, .task = MazeTask::Task1}, layout);
  Eigen::VectorXf obs;
  core::StepResult r;
  int checked = 0;
  for (int row = 0; row < layout.height; ++row)
    for (int col = 0; col < layout.width; ++col) {
      if (layout.isWall(row, col)) continue;
      for (int a = 0; a < 4; ++a) {
        env.reset(1, obs);
        env.placeRobot({row, col});
        env.step(act(a), r);
        const bool moved = !(env.robot() == MazeCell{row, col});
        // Frame 1 of the result is the reading at (row, col) before the move.
        EXPECT_EQ(r.observation[8 + MazeEnv::kBlockedIndex[a]] == 1.0f, !moved) << row << "," << col << " a" << a;
        ++checked;
      }
    }
  EXPECT_GT(checked, 100);
}

TEST(MazeEnv, FramesShiftBackInTime) {
  MazeEnv env = smallEnv({.frameStack = 3});
  Eigen::VectorXf obs;
  env.reset(1, obs);
  ASSERT_EQ(obs.size(), 24);
  EXPECT_EQ(obs.segment<8>(0), obs.segment<8>(8));  // seeded reset fills the stack
  EXPECT_EQ(obs.segment<8>(0), obs.segment<8>(16));
  core::StepResult r;
  const Eigen::VectorXf atStart = obs.segment<8>(0);
  env.step(act(Right), r);
  EXPECT_EQ(r.observation.segment<8>(8), atStart);
  const Eigen::VectorXf atSecond = r.observation.segment<8>(0);
  env.step(act(Right), r);
  EXPECT_EQ(r.observation.segment<8>(8), atSecond);
  EXPECT_EQ(r.observation.segment<8>(16), atStart);
}

TEST(MazeEnv, GoalEndsTheEpisodeAndResetReturnsToTheStart) {
  MazeEnv env = smallEnv({.frameStack = 1});
  Eigen::VectorXf obs;
  env.reset(3, obs);
  core::StepResult r;
  env.step(act(Right), r);
  env.step(act(Left), r);
  env.step(act(Right), r);
  env.step(act(Right), r);
  EXPECT_FALSE(r.terminated);
  env.step(act(Right), r);
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_EQ(r.rewardTerms[0], 1.0);
  EXPECT_EQ(r.rewardTerms[3], 5.0);  // steps_to_goal
  EXPECT_EQ(env.goalReaches(1), 1);
  env.reset(std::nullopt, obs);
  EXPECT_EQ(env.robot(), (MazeCell{1, 1}));
  // The lifetime continues: the step count is not reset.
  EXPECT_EQ(env.lifetimeSteps(), 5);
  // A reset without a reach (a truncation) leaves the robot where it is.
  env.step(act(Right), r);
  env.reset(std::nullopt, obs);
  EXPECT_EQ(env.robot(), (MazeCell{1, 2}));
  for (int i = 0; i < 2; ++i) env.step(act(Right), r);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.rewardTerms[3], 3.0);
}

TEST(MazeEnv, ContinuingGoalIsATruncationWhoseObservationIsTheStarts) {
  // goal_terminal false, the original code's stream: the reach step is not terminal, the robot is
  // back at the start within the step and the observation is the start's reading (newest first).
  MazeEnv env = smallEnv({.frameStack = 2, .goalTerminal = false});
  Eigen::VectorXf obs, startReading;
  env.reset(3, obs);
  startReading = obs.head(MazeEnv::kFrameSize);
  core::StepResult r;
  for (int i = 0; i < 2; ++i) env.step(act(Right), r);
  const Eigen::VectorXf besideGoal = r.observation.head(MazeEnv::kFrameSize);
  env.step(act(Right), r);
  EXPECT_FALSE(r.terminated);
  EXPECT_TRUE(r.truncated);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_EQ(env.robot(), (MazeCell{1, 1}));
  EXPECT_EQ(r.observation.head(MazeEnv::kFrameSize), startReading);
  EXPECT_EQ(r.observation.tail(MazeEnv::kFrameSize), besideGoal);  // the older frame is the one before the reach
  // The pipeline's reset after the truncation changes nothing.
  env.reset(std::nullopt, obs);
  EXPECT_EQ(obs, r.observation);
  EXPECT_EQ(env.robot(), (MazeCell{1, 1}));
  for (int i = 0; i < 3; ++i) env.step(act(Right), r);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(env.goalReaches(1), 2);
}

TEST(MazeEnv, BatterySwitchesTasksByStepCount) {
  MazeEnv env = smallEnv({.frameStack = 1, .stepsPerTask = 1000});
  Eigen::VectorXf obs;
  env.reset(5, obs);
  core::StepResult r;
  std::set<int> goalsTask2, startsTask3;
  std::array<double, 3> termSums{};
  core::Rng rng(9);
  for (int i = 0; i < 4000; ++i) {
    const int taskBefore = env.currentTask();
    const long long expectedTask = std::min<long long>(3, 1 + env.lifetimeSteps() / 1000);
    ASSERT_EQ(taskBefore, expectedTask) << "step " << i;
    if (taskBefore == 2) goalsTask2.insert(env.goal().row);
    if (taskBefore != 2) {
      ASSERT_EQ(env.goal(), (MazeCell{1, 4}));
    }
    env.step(act(static_cast<int>(rng.integer(4))), r);
    for (int t = 0; t < 3; ++t) {
      termSums[static_cast<std::size_t>(t)] += r.rewardTerms[t];
      if (r.rewardTerms[t] > 0) {
        ASSERT_EQ(t + 1, taskBefore);
      }
    }
    if (r.terminated) {
      env.reset(std::nullopt, obs);
      if (env.currentTask() == 3)
        startsTask3.insert(env.robot().row);
      else
        ASSERT_EQ(env.robot(), (MazeCell{1, 1}));
    }
  }
  EXPECT_EQ(env.currentTask(), 3);  // task 3 continues after the battery
  EXPECT_EQ(goalsTask2.size(), 3u);
  EXPECT_EQ(startsTask3.size(), 3u);
  for (int t = 1; t <= 3; ++t)
    EXPECT_EQ(termSums[static_cast<std::size_t>(t - 1)], static_cast<double>(env.goalReaches(t)));
  EXPECT_GT(env.goalReaches(3), 0);
}

TEST(MazeEnv, SingleTaskSettingsHoldTheirRules) {
  MazeEnv env = smallEnv({.frameStack = 1, .stepsPerTask = 10, .task = MazeTask::Task3});
  Eigen::VectorXf obs;
  env.reset(2, obs);
  core::StepResult r;
  core::Rng rng(1);
  for (int i = 0; i < 500; ++i) {
    env.step(act(static_cast<int>(rng.integer(4))), r);
    ASSERT_EQ(env.currentTask(), 3);
    ASSERT_EQ(env.goal(), (MazeCell{1, 4}));
    if (r.terminated) env.reset(std::nullopt, obs);
  }
}

TEST(MazeEnv, SameSeedSameLifetimeAndSnapshotRestores) {
  auto run = [](MazeEnv& env, core::Rng& rng, int steps, std::vector<float>& trace) {
    Eigen::VectorXf obs;
    core::StepResult r;
    for (int i = 0; i < steps; ++i) {
      env.step(act(static_cast<int>(rng.integer(4))), r);
      trace.insert(trace.end(), r.observation.data(), r.observation.data() + r.observation.size());
      trace.push_back(static_cast<float>(r.reward));
      if (r.terminated) env.reset(std::nullopt, obs);
      trace.push_back(static_cast<float>(env.robot().row * 100 + env.robot().col));
    }
  };
  MazeEnv a = smallEnv({.frameStack = 4, .stepsPerTask = 40});
  MazeEnv b = smallEnv({.frameStack = 4, .stepsPerTask = 40});
  Eigen::VectorXf obs;
  a.reset(7, obs);
  b.reset(7, obs);
  core::Rng rngA(3), rngB(3);
  std::vector<float> traceA, traceB;
  run(a, rngA, 300, traceA);
  run(b, rngB, 300, traceB);
  EXPECT_EQ(traceA, traceB);

  // Snapshot in task 3 (after 2 × 40 steps), continue, restore into a fresh env, continue again.
  const std::string snapshot = a.snapshot();
  const core::Rng::State actions = rngA.state();
  std::vector<float> after, restored;
  run(a, rngA, 200, after);
  MazeEnv c = smallEnv({.frameStack = 4, .stepsPerTask = 40});
  c.restore(snapshot);
  rngA.setState(actions);
  run(c, rngA, 200, restored);
  EXPECT_EQ(after, restored);
  EXPECT_EQ(c.goalReaches(1), a.goalReaches(1));
  EXPECT_THROW(c.restore(snapshot.substr(0, 10)), core::InputError);
}

TEST(MazeEnv, RegisteredWithItsParameters) {
  const auto& entry = core::testing::catalog().scenes.find("maze", {}, "scene");
  std::set<std::string> keys;
  for (const auto& spec : entry.paramSpecs()) keys.insert(spec.key);
  for (const char* key : {"maze_file", "frame_stack", "steps_per_task", "task", "max_episode_steps"})
    EXPECT_TRUE(keys.count(key)) << key;
  core::ParamSet params(entry.paramSpecs());
  params.set("maze_file", std::string(DOJO_SOURCE_DIR) + "/resources/mazes/maze3.txt");
  params.set("frame_stack", 5LL);
  auto env = entry.create(params);
  EXPECT_EQ(env->observationSpace().flatSize(), 40);
  params.set("maze_file", std::string("/no/such.txt"));
  EXPECT_THROW(entry.create(params), core::InputError);
}

}  // namespace
}  // namespace dojo::scenes
