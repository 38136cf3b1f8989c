// `robodojo sweep` and `robodojo study --storage` end to end on Optuna: validation errors, an
// unreachable database, a SQLite sweep with two workers that is continued, and on a PostgreSQL
// cluster started here: two sweep processes started at the same moment on a new database, one
// worker killed with SIGKILL mid-trial, and a distributed study with the local study's aggregate.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "postgres_cluster.h"
#include "process_runner.h"

namespace dojo::cli_test {
namespace {

// A sweep of short cartpole PPO trials (`steps` each, an evaluation and a checkpoint every quarter).
std::string tinySweep(int trials, long long steps = 2000) {
  const std::string quarter = std::to_string(steps / 4);
  return "name: tiny\n"
         "use_presets: false\n"
         "base:\n"
         "  scene: {id: cartpole, params: {max_episode_steps: 100}}\n"
         "  algorithm: {id: ppo, params: {n_steps: 32, batch_size: 64}}\n"
         "  trainer: {steps: " +
         std::to_string(steps) + ", n_envs: 2, eval_every: " + quarter +
         ", eval_episodes: 2, checkpoint_every: " + quarter +
         ", log_every: 0}\n"
         "space:\n"
         "  algorithm.learning_rate: {type: float, low: 1.0e-4, high: 3.0e-3, log: true}\n"
         "  algorithm.n_epochs: {type: int, low: 2, high: 6}\n"
         "  algorithm.activation_fn: {type: categorical, choices: [tanh, relu]}\n"
         "pruner: {name: median, startup_trials: 2}\n"
         "sampler: {name: tpe, seed: 3, startup_trials: 3}\n"
         "trials: " +
         std::to_string(trials) + "\n";
}

// One row of `robodojo sweep --status`.
struct StatusRow {
  int number = -1;
  std::string state;
  int retryOf = -1;
};

std::vector<StatusRow> parseStatus(const std::string& out) {
  std::vector<StatusRow> rows;
  const std::regex row(R"(^\s*(\d+)\s+(COMPLETE|PRUNED|FAIL|RUNNING|WAITING)\b.*?(\(retry of (\d+)\))?$)");
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    rows.push_back({std::stoi(m[1]), m[2], m[4].matched ? std::stoi(m[4]) : -1});
  }
  return rows;
}

// Every trial ended COMPLETE, PRUNED or FAIL with exactly one retry; `budget` of them count; no
// number appears twice.
void expectNoneLostOrDuplicated(const std::vector<StatusRow>& rows, int budget, const std::string& out) {
  std::map<int, int> seen, retries;
  int counted = 0;
  for (const auto& r : rows) {
    EXPECT_EQ(++seen[r.number], 1) << "trial " << r.number << " listed twice\n" << out;
    EXPECT_TRUE(r.state == "COMPLETE" || r.state == "PRUNED" || r.state == "FAIL") << r.state << "\n" << out;
    if (r.state != "FAIL") ++counted;
    if (r.retryOf >= 0) ++retries[r.retryOf];
  }
  EXPECT_EQ(counted, budget) << out;
  for (const auto& r : rows) {
    if (r.state == "FAIL") {
      EXPECT_EQ(retries[r.number], 1) << "failed trial " << r.number << " not retried\n" << out;
    }
  }
  for (const auto& [retried, count] : retries) {
    const int failed = retried;  // a plain copy: clang 14 cannot capture a structured binding
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const StatusRow& r) { return r.number == failed; });
    EXPECT_TRUE(it != rows.end() && it->state == "FAIL") << "trial " << failed << " retried but not failed\n" << out;
    EXPECT_EQ(count, 1) << out;
  }
}

// The child processes of `pid` (from /proc).
std::vector<pid_t> childrenOf(pid_t pid) {
  std::vector<pid_t> out;
  std::istringstream text(readText("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children"));
  for (pid_t child = 0; text >> child;) out.push_back(child);
  return out;
}

#define REQUIRE_OPTUNA()                                                         \
  if (!optunaAvailable())                                                        \
  GTEST_SKIP() << "/usr/bin/python3 cannot import optuna and psycopg2 (install " \
                  "python3-optuna)"

TEST(CliSweep, ShippedSweepsValidate) {
  REQUIRE_OPTUNA();
  ScratchDir dir;
  for (const char* sweep : {"cartpole_ppo.yaml", "pendulum_sac.yaml"}) {
    const auto path = std::filesystem::path(DOJO_SOURCE_DIR) / "resources" / "sweeps" / sweep;
    const ProcessResult result = runRobodojo({"sweep", path.string(), "--dry-run"}, dir.path());
    EXPECT_EQ(result.exitCode, 0) << sweep << ": " << result.err;
    EXPECT_NE(result.out.find("algorithm.learning_rate: float"), std::string::npos) << result.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "sweeps"));
}

TEST(CliSweep, BadSweepFilesExitTwoNamingFileLineAndKey) {
  ScratchDir dir;
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {"algorithm.n_epochs: {", "algorithm.n_epoch: {", "s.yaml:9:3: algorithm.n_epoch: unknown parameter 'n_epoch'"},
      {"low: 2, high: 6", "low: 6, high: 2", "s.yaml:9:49: space.algorithm.n_epochs.high: invalid range"},
      {"low: 1.0e-4, high: 3.0e-3, log: true", "low: 0.0, high: 3.0e-3, log: true",
       "s.yaml:8:47: space.algorithm.learning_rate.low: invalid range: a log range needs low > 0"},
      {"low: 1.0e-4, high: 3.0e-3", "low: 1.0e-4, high: 30.0",
       "s.yaml:8:3: algorithm.learning_rate: 30.0 is out of range"},
      {"choices: [tanh, relu]", "choices: [tanh, rellu]",
       "s.yaml:10:3: algorithm.activation_fn: 'rellu' is not one of"},
      {"pruner: {name: median", "pruner: {name: medain",
       "s.yaml:11:16: pruner: unknown value 'medain' (did you mean 'median'?)"},
      {"\ntrials: ", "\ntrails: ", "s.yaml:13:1: trails: unknown key (did you mean 'trials'?)"},
  };
  for (const auto& c : cases) {
    std::string text = tinySweep(4);
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    writeText(dir / "s.yaml", text);
    const ProcessResult result = runRobodojo({"sweep", "s.yaml"}, dir.path());
    EXPECT_EQ(result.exitCode, 2) << c.to << "\n" << result.out << result.err;
    EXPECT_NE(result.err.find(c.expected), std::string::npos) << c.to << "\n" << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "sweeps"));
}

TEST(CliSweep, UnreachableOrUnsupportedStorageExitsTwoAndWritesNothing) {
  REQUIRE_OPTUNA();
  ScratchDir dir;
  writeText(dir / "s.yaml", tinySweep(2));
  const ProcessResult unreachable =
      runRobodojo({"sweep", "s.yaml", "--storage", "postgresql://dojo@127.0.0.1:1/nowhere"}, dir.path());
  EXPECT_EQ(unreachable.exitCode, 2) << unreachable.out << unreachable.err;
  EXPECT_NE(unreachable.err.find("cannot use the database postgresql://dojo@127.0.0.1:1/nowhere"), std::string::npos)
      << unreachable.err;
  const ProcessResult unsupported = runRobodojo({"sweep", "s.yaml", "--storage", "mysql://x@y/z"}, dir.path());
  EXPECT_EQ(unsupported.exitCode, 2);
  EXPECT_NE(unsupported.err.find("--storage: unsupported URL"), std::string::npos) << unsupported.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "sweeps"));
}

TEST(CliSweep, SqliteSweepWithTwoWorkersRunsItsBudgetAndContinuesSlow) {
  REQUIRE_OPTUNA();
  ScratchDir dir;
  writeText(dir / "s.yaml", tinySweep(4));
  const ProcessResult first = runRobodojo({"sweep", "s.yaml", "--workers", "2"}, dir.path());
  ASSERT_EQ(first.exitCode, 0) << first.out << first.err;
  const auto rows = parseStatus(runRobodojo({"sweep", "s.yaml", "--status"}, dir.path()).out);
  expectNoneLostOrDuplicated(rows, 4, first.out);
  for (const auto& r : rows) {
    const auto folder = dir / ("sweeps/tiny/trials/000" + std::to_string(r.number));
    EXPECT_TRUE(std::filesystem::exists(folder / "config.yaml")) << folder;
    EXPECT_TRUE(std::filesystem::exists(folder / "eval.csv")) << folder;
  }
  EXPECT_NE(first.out.find("best so far: trial"), std::string::npos) << first.out;

  // Continuing with a larger budget adds trials to the same study; a changed space is refused.
  const ProcessResult more = runRobodojo({"sweep", "s.yaml", "--trials", "5"}, dir.path());
  ASSERT_EQ(more.exitCode, 0) << more.out << more.err;
  EXPECT_NE(more.out.find("continuing sweep 'tiny'"), std::string::npos) << more.out;
  expectNoneLostOrDuplicated(parseStatus(more.out), 5, more.out);
  std::string changed = tinySweep(5);
  changed.replace(changed.find("high: 6"), 7, "high: 8");
  writeText(dir / "s.yaml", changed);
  const ProcessResult refused = runRobodojo({"sweep", "s.yaml"}, dir.path());
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("a different sweep named 'tiny'"), std::string::npos) << refused.err;
}

// A PostgreSQL cluster for the tests below, started once (skipped when the binaries are missing).
class CliSweepPostgres : public PostgresClusterTest<CliSweepPostgres> {};

TEST_F(CliSweepPostgres, KilledWorkerTrialIsRetriedAndNoneIsLostOrDuplicatedSlow) {
  ASSERT_TRUE(s_cluster->createDatabase("sweep_kill"));
  const std::string url = s_cluster->url("sweep_kill");
  ScratchDir dir;
  // Trials of about 4 s on an idle machine, so the kill below lands inside one (at 3200 steps a
  // trial ended before the kill whenever the machine was quiet).
  writeText(dir / "s.yaml", tinySweep(8, 24000));

  // Two sweep processes at the same moment on the new database: the schema and study are made once.
  RobodojoProcess a({"sweep", "s.yaml", "--storage", url, "--out", "shared"}, dir.path());
  RobodojoProcess b({"sweep", "s.yaml", "--storage", url, "--out", "shared"}, dir.path());

  // Kill a's worker with SIGKILL once its first trial has trained for a moment.
  pid_t worker = -1;
  for (int i = 0; i < 600 && worker < 0; ++i) {
    for (pid_t w : childrenOf(a.pid()))
      if (!childrenOf(w).empty()) worker = w;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_GT(worker, 0) << "a's worker never started a trial";
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  ::kill(worker, SIGKILL);

  const ProcessResult ra = a.wait(240);
  const ProcessResult rb = b.wait(240);
  EXPECT_EQ(ra.exitCode, 128 + SIGKILL) << ra.out << ra.err;
  ASSERT_EQ(rb.exitCode, 0) << rb.out << rb.err;
  EXPECT_EQ(ra.err.find("already exists"), std::string::npos) << ra.err;
  EXPECT_EQ(rb.err.find("already exists"), std::string::npos) << rb.err;
  const ProcessResult status = runRobodojo({"sweep", "s.yaml", "--storage", url, "--status"}, dir.path());
  const auto rows = parseStatus(status.out);
  expectNoneLostOrDuplicated(rows, 8, status.out);
  EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [](const StatusRow& r) { return r.state == "FAIL"; }))
      << "the killed worker's trial should be FAIL and retried\n"
      << status.out;
  EXPECT_NE(rb.out.find("retry of trial"), std::string::npos) << rb.out;
}

TEST_F(CliSweepPostgres, DistributedStudyWritesTheLocalStudysAggregate) {
  ASSERT_TRUE(s_cluster->createDatabase("study_dist"));
  ScratchDir dir;
  writeText(dir / "s.yaml",
            "name: pair\n"
            "seeds: 2\n"
            "use_presets: false\n"
            "default_metrics: false\n"
            "base:\n"
            "  scene: {id: cartpole, params: {max_episode_steps: 50}}\n"
            "  algorithm: {id: ppo, params: {n_steps: 32, batch_size: 32, n_epochs: 2}}\n"
            "  trainer: {steps: 800, n_envs: 2, eval_every: 400, eval_episodes: 2, checkpoint_every: 400}\n"
            "axes:\n"
            "  lr:\n"
            "    slow: {set: {learning_rate: 1.0e-4}}\n"
            "    fast: {set: {learning_rate: 1.0e-2}}\n"
            "metrics:\n"
            "  - {name: final_eval, source: eval_last, column: mean_return}\n"
            "  - {name: episodes, source: summary, column: episodes}\n"
            "  - {name: mean_length, source: metrics_mean, column: length}\n");
  const ProcessResult local = runRobodojo({"study", "s.yaml", "--out", "local", "--jobs", "2"}, dir.path());
  ASSERT_EQ(local.exitCode, 0) << local.err;
  const ProcessResult dist = runRobodojo(
      {"study", "s.yaml", "--out", "dist", "--storage", s_cluster->url("study_dist"), "--workers", "2"}, dir.path());
  ASSERT_EQ(dist.exitCode, 0) << dist.out << dist.err;
  const std::string localCsv = readText(dir / "local" / "aggregate.csv");
  ASSERT_FALSE(localCsv.empty());
  EXPECT_EQ(readText(dir / "dist" / "aggregate.csv"), localCsv);
  EXPECT_EQ(readText(dir / "dist" / "curves" / "fast.csv"), readText(dir / "local" / "curves" / "fast.csv"));
}

}  // namespace
}  // namespace dojo::cli_test
