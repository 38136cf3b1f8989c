// CurriculumSchedule (the advance rule, live rule changes, save/load) and the scene-side
// declaration (linear values, rounding, the declaration check).
#include "core/train/curriculum_schedule.h"

#include <gtest/gtest.h>

#include "core/base/binary_io.h"
#include "core/base/input_error.h"
#include "core/env/curriculum_param.h"
#include "tests/core/train/curriculum_test_scene.h"

namespace dojo::core {
namespace {

CurriculumSettings rule(int window, double threshold, int steps, double level = 0.0) {
  CurriculumSettings s;
  s.enabled = true;
  s.window = window;
  s.threshold = threshold;
  s.steps = steps;
  s.level = level;
  return s;
}

// Adds `count` episodes with the same flag; returns how many advances they caused.
int feed(CurriculumSchedule& schedule, int count, bool success) {
  int advances = 0;
  for (int i = 0; i < count; ++i) advances += schedule.addEpisode(success).has_value() ? 1 : 0;
  return advances;
}

TEST(CurriculumSchedule, AdvancesOnlyWhenTheWindowIsFullAndStrictlyAboveTheThreshold) {
  CurriculumSchedule schedule(rule(10, 0.7, 8));
  EXPECT_EQ(schedule.level(), 0.0);
  // Nine successes: the window is not full yet.
  EXPECT_EQ(feed(schedule, 9, true), 0);
  EXPECT_EQ(schedule.windowEpisodes(), 9);
  // The tenth fills it at rate 1 > 0.7: one step of 1/8, and the window is cleared.
  const auto change = schedule.addEpisode(true);
  ASSERT_TRUE(change.has_value());
  EXPECT_EQ(change->oldLevel, 0.0);
  EXPECT_EQ(change->newLevel, 0.125);
  EXPECT_EQ(change->successRate, 1.0);
  EXPECT_EQ(change->windowEpisodes, 10);
  EXPECT_EQ(schedule.windowEpisodes(), 0);

  // Exactly at the threshold (7 of 10) is not enough; the window slides, one more success tips it.
  EXPECT_EQ(feed(schedule, 3, false), 0);
  EXPECT_EQ(feed(schedule, 7, true), 0);
  EXPECT_DOUBLE_EQ(schedule.successRate(), 0.7);
  EXPECT_EQ(schedule.level(), 0.125);
  const auto next = schedule.addEpisode(true);  // drops the oldest failure: 8 of 10
  ASSERT_TRUE(next.has_value());
  EXPECT_DOUBLE_EQ(next->successRate, 0.8);
  EXPECT_EQ(next->newLevel, 0.25);
}

TEST(CurriculumSchedule, ClampsAtOneAndStopsReportingChanges) {
  CurriculumSchedule schedule(rule(2, 0.5, 3));
  EXPECT_EQ(feed(schedule, 6, true), 3);
  EXPECT_EQ(schedule.level(), 1.0);  // 1/3 + 1/3 + 1/3, then min(1, ·)
  EXPECT_EQ(feed(schedule, 10, true), 0);
  EXPECT_EQ(schedule.level(), 1.0);
  // A start level near the top is clamped by the step too.
  CurriculumSchedule high(rule(1, 0.0, 4, 0.9));
  const auto change = high.addEpisode(true);
  ASSERT_TRUE(change.has_value());
  EXPECT_EQ(change->newLevel, 1.0);
}

TEST(CurriculumSchedule, LiveRuleChangesAndLevelEdits) {
  CurriculumSchedule schedule(rule(10, 0.7, 4));
  EXPECT_EQ(feed(schedule, 6, true), 0);
  // A smaller window keeps its newest flags and can advance at once on the next episode.
  schedule.setRule(rule(4, 0.7, 4));
  EXPECT_EQ(schedule.windowEpisodes(), 4);
  EXPECT_EQ(feed(schedule, 1, true), 1);
  EXPECT_EQ(schedule.level(), 0.25);
  // A threshold of 1 can never be exceeded.
  schedule.setRule(rule(4, 1.0, 4));
  EXPECT_EQ(feed(schedule, 20, true), 0);
  // Setting the level clears the window and clamps.
  const CurriculumChange edit = schedule.setLevel(0.6);
  EXPECT_EQ(edit.oldLevel, 0.25);
  EXPECT_EQ(edit.newLevel, 0.6);
  EXPECT_EQ(schedule.windowEpisodes(), 0);
  EXPECT_EQ(schedule.setLevel(7.0).newLevel, 1.0);
}

TEST(CurriculumSchedule, SaveAndLoadContinueIdentically) {
  CurriculumSchedule original(rule(5, 0.5, 8));
  const bool pattern[] = {true, false, true, true, true, false, true, false, true};
  for (bool flag : pattern) original.addEpisode(flag);
  BinaryWriter out;
  original.save(out);

  CurriculumSchedule restored(rule(5, 0.5, 8));
  BinaryReader in(out.bytes(), "test");
  restored.load(in);
  EXPECT_EQ(restored.level(), original.level());
  EXPECT_EQ(restored.windowEpisodes(), original.windowEpisodes());
  for (int i = 0; i < 40; ++i) {
    const bool flag = (i * 7) % 3 != 0;
    const auto a = original.addEpisode(flag);
    const auto b = restored.addEpisode(flag);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    EXPECT_EQ(original.level(), restored.level()) << i;
  }

  // Malformed states are refused without a crash.
  std::string bytes = out.bytes();
  BinaryReader truncated(bytes.substr(0, bytes.size() - 1), "test");
  EXPECT_THROW(restored.load(truncated), InputError);
  BinaryWriter badLevel;
  badLevel.write<std::uint32_t>(1);
  badLevel.write(1.5);
  badLevel.writeVector(std::vector<std::uint8_t>{});
  BinaryReader bad(badLevel.bytes(), "test");
  EXPECT_THROW(restored.load(bad), InputError);
}

TEST(CurriculumParam, LinearValuesAndRounding) {
  const CurriculumParam extent{.key = "extent", .atZero = 0.01, .atOne = 0.10};
  EXPECT_DOUBLE_EQ(curriculumValue(extent, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(curriculumValue(extent, 0.5), 0.055);
  EXPECT_DOUBLE_EQ(curriculumValue(extent, 1.0), 0.10);
  EXPECT_DOUBLE_EQ(curriculumValue(extent, 2.0), 0.10);  // clamped
  // The gripper's object count round(3 + 2λ) with Python's halves-to-even: 3, 4, 4, 4, 5.
  const CurriculumParam objects{.key = "objects", .atZero = 3, .atOne = 5, .rounding = CurriculumRounding::HalfEven};
  EXPECT_EQ(curriculumValue(objects, 0.0), 3.0);
  EXPECT_EQ(curriculumValue(objects, 0.25), 4.0);  // 3.5 → 4
  EXPECT_EQ(curriculumValue(objects, 0.5), 4.0);
  EXPECT_EQ(curriculumValue(objects, 0.75), 4.0);  // 4.5 → 4
  EXPECT_EQ(curriculumValue(objects, 1.0), 5.0);
  const CurriculumParam away{.key = "objects", .atZero = 3, .atOne = 5, .rounding = CurriculumRounding::HalfAwayZero};
  EXPECT_EQ(curriculumValue(away, 0.75), 5.0);  // 4.5 → 5
}

TEST(CurriculumParam, SceneParamsAtLevelAndTheDeclarationCheck) {
  const ParamSet base(testing::CurriculumCountingEnv::specs());
  const std::vector<CurriculumParam> declared = {
      {.key = "difficulty", .atZero = 0.0, .atOne = 1.0},
      {.key = "items", .atZero = 1, .atOne = 5, .rounding = CurriculumRounding::HalfEven}};
  const ParamSet atHalf = sceneParamsAtLevel(base, declared, 0.5);
  EXPECT_DOUBLE_EQ(atHalf.number("difficulty"), 0.5);
  EXPECT_EQ(std::get<long long>(atHalf.value("items")), 3);
  EXPECT_EQ(atHalf.number("episode_length"), base.number("episode_length"));
  EXPECT_NO_THROW(checkCurriculumDeclaration("t", declared, base));

  // Declarations that cannot work are programming errors, named by scene and key.
  const auto message = [&](const std::vector<CurriculumParam>& params) {
    try {
      checkCurriculumDeclaration("t", params, base);
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{.key = "nope"}}).find("'nope' is not a parameter"), std::string::npos);
  EXPECT_NE(message({{.key = "episode_length", .atZero = 1, .atOne = 4, .rounding = CurriculumRounding::HalfEven}})
                .find("Restart"),
            std::string::npos);
  EXPECT_NE(message({{.key = "items", .atZero = 1, .atOne = 5}}).find("rounding"), std::string::npos);
  EXPECT_NE(message({{.key = "difficulty", .atZero = 0, .atOne = 2}}).find("range"), std::string::npos);
  EXPECT_NE(message({declared[0], declared[0]}).find("twice"), std::string::npos);
}

}  // namespace
}  // namespace dojo::core
