// The study aggregate's goal metrics (the crawler study's t_g, n_s, Δn_s and f_r) on a
// hand-made metrics.csv.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/train/study_aggregate.h"

namespace dojo::core {
namespace {

// A run folder whose metrics.csv has 250 episodes: the first success at row 10 (step 1100,
// 12.5 s), then every even row succeeds; successful lengths fall from 300 to 100.
std::filesystem::path writeRun() {
  const auto dir = std::filesystem::temp_directory_path() / ("dojo_goal_metrics_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "metrics.csv");
  out << "step,episode,behaviour,agent,return,length,success,wall_time\n";
  for (int row = 0; row < 250; ++row) {
    const bool success = row == 10 || (row > 10 && row % 2 == 0);
    const int length = success ? (row < 130 ? 300 : 100) : 1000;
    const double wall = row == 10 ? 12.5 : 10.0 + row;
    out << 100 * (row + 1) << "," << row + 1 << ",Crawler,0," << (row == 77 ? 950.5 : row * 0.5) << "," << length << ","
        << (success ? 1 : 0) << "," << wall << "\n";
  }
  return dir;
}

TEST(StudyGoalMetrics, FirstGoalStepsToGoalAndItsChange) {
  const auto dir = writeRun();
  // t_g: the first success (row 10).
  EXPECT_EQ(*readRunMetric(dir, {"t_g_s", MetricSource::FirstSuccessWall, "success"}), 12.5);
  EXPECT_EQ(*readRunMetric(dir, {"t_g_steps", MetricSource::FirstSuccessStep, "success"}), 1100);
  // Successes: row 10 and even rows 12..248 = 1 + 119 = 120. The first 100 are rows 10..208:
  // rows < 130 (10, 12..128: 1 + 59 = 60) have length 300, the other 40 have 100 → mean 220.
  // The last 100 are rows 50..248: rows 50..128 (40) at 300, 60 at 100 → mean 180.
  EXPECT_DOUBLE_EQ(*readRunMetric(dir, {"n_s", MetricSource::SuccessLengthLast, "success"}), 180.0);
  EXPECT_DOUBLE_EQ(*readRunMetric(dir, {"dn_s", MetricSource::SuccessLengthChange, "success"}),
                   (180.0 / 220.0 - 1.0) * 100.0);
  // f_r: the largest episode return.
  EXPECT_EQ(*readRunMetric(dir, {"f_r", MetricSource::MetricsMax, "return"}), 950.5);
  // No such column: no value.
  EXPECT_FALSE(readRunMetric(dir, {"x", MetricSource::FirstSuccessWall, "goal"}).has_value());
  std::filesystem::remove_all(dir);
}

TEST(StudyGoalMetrics, NoSuccessGivesNoValue) {
  const auto dir = std::filesystem::temp_directory_path() / ("dojo_goal_none_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "metrics.csv") << "step,episode,behaviour,agent,return,length,success,wall_time\n"
                                     << "10,1,a,0,1,10,0,0.5\n";
  EXPECT_FALSE(readRunMetric(dir, {"n_s", MetricSource::SuccessLengthLast, "success"}).has_value());
  EXPECT_FALSE(readRunMetric(dir, {"t_g", MetricSource::FirstSuccessStep, "success"}).has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dojo::core
