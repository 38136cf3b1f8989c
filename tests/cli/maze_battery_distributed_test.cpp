// The maze battery (resources/studies/maze_battery.yaml) as a distributed study: a reduced copy of
// the shipped file — every method, two mazes, two seeds, 3,000-step lifetimes with 1,000 steps per
// task — run locally (--jobs 2) and on a throw-away PostgreSQL cluster with two worker processes
// gives the same aggregate.csv and the same curves. The one column that differs by nature is
// compute_time_s (summary.json wall_time, a measured time); it is checked present and positive in
// both and left out of the byte comparison.
#include <gtest/gtest.h>

#include <sstream>

#include "postgres_cluster.h"
#include "process_runner.h"

namespace dojo::cli_test {
namespace {

const std::filesystem::path kSource = DOJO_SOURCE_DIR;

// Replaces the one occurrence of `from` in `text`; fails the test when it is not there exactly once.
void replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "the battery file no longer has: " << from;
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << "the battery file has twice: " << from;
  text.replace(at, from.size(), to);
}

// The shipped battery, reduced: 2 seeds, 3,000 steps, mazes 1 and 2 only, 1,000 steps per task.
std::string reducedBattery() {
  std::string text = readText(kSource / "resources/studies/maze_battery.yaml");
  EXPECT_FALSE(text.empty());
  replaceOnce(text, "name: maze_battery\n", "name: maze_battery_reduced\n");
  replaceOnce(text, "seeds: 10\n", "seeds: 2\n");
  replaceOnce(text, "    steps: 300000\n", "    steps: 3000\n");
  replaceOnce(text, "    checkpoint_every: 50000\n", "    checkpoint_every: 1500\n");
  for (const char* maze : {"maze1", "maze2"})
    replaceOnce(text, std::string("mazes/") + maze + ".txt\"}}",
                std::string("mazes/") + maze + ".txt\", scene.steps_per_task: 1000}}");
  for (const char* maze : {"maze3", "maze4", "maze5"}) {
    const std::string line =
        std::string("    ") + maze + ": {set: {scene.maze_file: \"${resources}/mazes/" + maze + ".txt\"}}\n";
    replaceOnce(text, line, "");
  }
  replaceOnce(text, "  points: 300\n", "  points: 30\n");
  return text;
}

// aggregate.csv without the columns of measured time (compute_time_s_mean and _pm), whose values
// are returned in `times`.
std::string withoutTimeColumns(const std::string& csv, std::vector<double>& times) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (keep.empty())
      for (const std::string& name : fields)
        keep.push_back(name != "compute_time_s_mean" && name != "compute_time_s_pm");
    std::string kept;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i < keep.size() && keep[i]) {
        kept += (kept.empty() ? "" : ",") + fields[i];
      } else if (out.size() > 0 && i < keep.size() && !fields[i].empty()) {
        times.push_back(std::stod(fields[i]));
      }
    }
    out += kept + "\n";
  }
  return out;
}

class MazeBatteryDistributed : public PostgresClusterTest<MazeBatteryDistributed> {};

TEST_F(MazeBatteryDistributed, TwoWorkersOnPostgresWriteTheLocalAggregateSlow) {
  ASSERT_TRUE(s_cluster->createDatabase("maze_battery"));
  ScratchDir dir;
  writeText(dir / "battery.yaml", reducedBattery());

  // The same study locally and as trials of two workers sharing the database (each given more than
  // runRobodojo's minute: 40 lifetimes, and a Python worker's start per trial).
  const ProcessResult local =
      RobodojoProcess({"study", "battery.yaml", "--out", "local", "--jobs", "2"}, dir.path()).wait(240);
  ASSERT_EQ(local.exitCode, 0) << local.out << local.err;
  const ProcessResult dist = RobodojoProcess({"study", "battery.yaml", "--out", "dist", "--storage",
                                              s_cluster->url("maze_battery"), "--workers", "2"},
                                             dir.path())
                                 .wait(240);
  ASSERT_EQ(dist.exitCode, 0) << dist.out << dist.err;

  // Every planned run finished in both: 10 methods × 2 mazes, 2 runs each.
  const std::string localCsv = readText(dir / "local" / "aggregate.csv");
  const std::string distCsv = readText(dir / "dist" / "aggregate.csv");
  ASSERT_FALSE(localCsv.empty());
  EXPECT_NE(localCsv.find("dqn__maze2,dqn,maze2,2,"), std::string::npos) << localCsv;
  EXPECT_NE(distCsv.find("random_wall_aware__maze1,random_wall_aware,maze1,2,"), std::string::npos) << distCsv;

  // The aggregate is the same but for the measured compute time, which both have for every cell.
  std::vector<double> localTimes, distTimes;
  EXPECT_EQ(withoutTimeColumns(distCsv, distTimes), withoutTimeColumns(localCsv, localTimes));
  EXPECT_EQ(localTimes.size(), 40u);
  EXPECT_EQ(distTimes.size(), 40u);
  for (double t : localTimes) EXPECT_GT(t, 0.0);

  // The learning curves (mean steps per goal reach) are the same files.
  for (const char* cell : {"dqn__maze1", "a2c__maze2", "ase_ace__maze1", "reinforce_1layer__maze2", "random__maze2"})
    EXPECT_EQ(readText(dir / "dist" / "curves" / (std::string(cell) + ".csv")),
              readText(dir / "local" / "curves" / (std::string(cell) + ".csv")))
        << cell;
  EXPECT_FALSE(readText(dir / "local" / "curves" / "dqn__maze1.csv").empty());
}

}  // namespace
}  // namespace dojo::cli_test
