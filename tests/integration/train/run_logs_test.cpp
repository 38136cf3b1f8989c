// The run folder's CSV logs through their one owner: RunLogSchema's columns and metric keys,
// RunLogWriter's lines, CsvTable and readRunMetricSeries reading them back (quoting, a behaviour
// name with a comma, a torn last line, file:line errors), and a real Session's folder read back
// by the study aggregate.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/input_error.h"
#include "core/env/env_factory.h"
#include "core/env/vec_env.h"
#include "core/rl/register_algorithms.h"
#include "core/train/csv_table.h"
#include "core/train/csv_text.h"
#include "core/train/run_directory.h"
#include "core/train/run_log_reader.h"
#include "core/train/run_log_writer.h"
#include "core/train/session.h"
#include "core/train/study_aggregate.h"
#include "scenes/all_scenes.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;

// A behaviour with the given name, reward terms and success flag.
BehaviourInfo behaviour(const std::string& name, const std::vector<std::string>& terms, bool success) {
  BehaviourInfo info;
  info.name = name;
  for (const auto& key : terms) info.rewardTerms.push_back({key, key, "", 1.0});
  info.definesSuccess = success;
  return info;
}

// Two behaviours sharing the term "b", the first named with a comma and quotes.
const std::string kCommaName = "left, \"big\" hand";
RunLogSchema twoHandSchema() {
  return RunLogSchema({behaviour(kCommaName, {"a", "b"}, true), behaviour("right", {"b", "c"}, false)},
                      {"train/loss", "entropy"});
}

EpisodeRecord episode(long long step, long long index, int b, const std::string& name, double ret,
                      std::vector<double> terms) {
  EpisodeRecord r;
  r.step = step;
  r.episode = index;
  r.behaviour = b;
  r.behaviourName = name;
  r.summary.agent = b;
  r.summary.episodeReturn = ret;
  r.summary.length = 10 * index;
  r.summary.success = b == 0;
  r.summary.termSums = Eigen::Map<Eigen::VectorXd>(terms.data(), static_cast<Eigen::Index>(terms.size()));
  r.wallTime = 0.25 * static_cast<double>(index);
  return r;
}

UpdateRecord update(long long step, long long index, int b, const std::string& name, double loss) {
  UpdateRecord r;
  r.step = step;
  r.update = index;
  r.behaviour = b;
  r.behaviourName = name;
  r.stats = {{"train/loss", loss}, {"entropy", -loss}};
  r.wallTime = 0.5;
  return r;
}

// A run folder's three logs written with the writer, as Session writes them.
void writeTwoHandRun(const std::filesystem::path& dir) {
  const RunLogWriter writer(twoHandSchema(), "test_algo");
  RunDirectory run(dir);
  run.create(writer.headers());
  run.append(RunLog::Metrics, writer.episodeRow(episode(20, 1, 0, kCommaName, 1.5, {1, 2})));
  run.append(RunLog::Metrics, writer.episodeRow(episode(20, 2, 1, "right", -3, {4, 5})));
  run.append(RunLog::Metrics, writer.episodeRow(episode(40, 3, 0, kCommaName, 2.5, {0.125, 0})));
  run.append(RunLog::Train, writer.updateRow(update(32, 1, 0, kCommaName, 0.75)));
  run.append(RunLog::Train, writer.updateRow(update(32, 2, 1, "right", 0.5)));
  EvalResult eval;
  eval.step = 40;
  eval.meanReturn = 7;
  eval.stdReturn = 1;
  eval.meanLength = 20;
  eval.definesSuccess = true;
  eval.successRate = 0.5;
  run.append(RunLog::Eval, writer.evalRow(eval));
  run.sync();
}

// The points of one key, or an empty list when the reader gave no such series.
std::vector<RunMetricPoint> seriesOf(const std::vector<RunMetricSeries>& all, const std::string& key) {
  for (const auto& s : all)
    if (s.key == key) return s.points;
  return {};
}

TEST(RunLogSchema, ColumnsAndMetricKeysComeFromOneTable) {
  const RunLogSchema schema = twoHandSchema();
  EXPECT_EQ(schema.rewardTerms(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(schema.termColumns(1), (std::vector<int>{1, 2}));
  EXPECT_EQ(schema.columns(RunLog::Metrics),
            (std::vector<std::string>{"step", "episode", "behaviour", "agent", "return", "length", "success",
                                      "wall_time", "reward/a", "reward/b", "reward/c"}));
  EXPECT_EQ(schema.columns(RunLog::Eval).back(), "success_rate");
  EXPECT_TRUE(schema.columns(RunLog::Events).empty());
  EXPECT_STREQ(runLogFileName(RunLog::Train), "train.csv");

  EXPECT_EQ(metricKeyOf(RunLog::Metrics, "return"), "rollout/ep_return");
  EXPECT_EQ(metricKeyOf(RunLog::Metrics, "length"), "rollout/ep_length");
  EXPECT_EQ(metricKeyOf(RunLog::Metrics, "reward/a"), "reward/a");
  EXPECT_EQ(metricKeyOf(RunLog::Metrics, "wall_time"), "");
  EXPECT_EQ(metricKeyOf(RunLog::Train, "entropy"), "train/entropy");
  EXPECT_EQ(metricKeyOf(RunLog::Train, "train/loss"), "train/loss");
  EXPECT_EQ(metricKeyOf(RunLog::Train, "update"), "");
  EXPECT_EQ(metricKeyOf(RunLog::Eval, "mean_return"), "eval/mean_return");
  EXPECT_EQ(metricKeyOf(RunLog::Eval, "std_return"), "");
  EXPECT_EQ(behaviourMetricKey("rollout/ep_return", "right", true), "rollout/ep_return/right");
  EXPECT_EQ(behaviourMetricKey("rollout/ep_return", "right", false), "rollout/ep_return");
}

TEST(RunLogWriter, OrdinaryRowsKeepTheirBytes) {
  // A plain single-behaviour run: the header and rows as the run folder has always had them.
  const RunLogWriter writer(RunLogSchema({behaviour("agent", {"alive"}, false)}, {"train/loss"}), "ppo");
  const auto headers = writer.headers();
  EXPECT_EQ(headers[0], "step,episode,behaviour,agent,return,length,wall_time,reward/alive");
  EXPECT_EQ(headers[1], "step,update,behaviour,wall_time,train/loss");
  EXPECT_EQ(headers[2], "step,mean_return,std_return,mean_length");
  EXPECT_EQ(headers[3], "");
  EpisodeRecord e = episode(12, 3, 0, "agent", 17.5, {0.1});
  e.summary.agent = 1;
  EXPECT_EQ(writer.episodeRow(e), "12,3,agent,1,17.5,30,0.750,0.1");
  UpdateRecord u = update(64, 2, 0, "agent", 0.0005);
  u.stats.pop_back();
  EXPECT_EQ(writer.updateRow(u), "64,2,agent,0.500,0.0005");
}

TEST(RunLogWriter, AStatisticOutsideTheHeaderIsAnInternalError) {
  const RunLogWriter writer(twoHandSchema(), "test_algo");
  UpdateRecord u = update(32, 1, 1, "right", 0.5);
  std::swap(u.stats[0], u.stats[1]);
  try {
    writer.updateRow(u);
    FAIL() << "a reordered statistic was written";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test_algo learner of behaviour 'right'"), std::string::npos) << what;
    EXPECT_NE(what.find("(entropy, train/loss)"), std::string::npos) << what;
    EXPECT_NE(what.find("(train/loss, entropy)"), std::string::npos) << what;
  }
  u.stats.pop_back();
  EXPECT_THROW(writer.updateRow(u), std::logic_error);
}

TEST(CsvText, QuotesOnlyWhatNeedsItAndSplitsItBack) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "two lines");
  std::vector<std::string> fields;
  ASSERT_TRUE(splitCsvLine("1,\"a,b\",\"x\"\"y\",,end\r", fields));
  EXPECT_EQ(fields, (std::vector<std::string>{"1", "a,b", "x\"y", "", "end"}));
  ASSERT_TRUE(splitCsvLine(csvLine({kCommaName, "", "3"}), fields));
  EXPECT_EQ(fields, (std::vector<std::string>{kCommaName, "", "3"}));
  EXPECT_FALSE(splitCsvLine("1,\"open", fields));
}

TEST(RunLogReader, RoundTripsAFolderWithACommaInABehaviourName) {
  ScratchDir dir;
  writeTwoHandRun(dir / "run");

  // The raw file quotes the name; the table gives it back whole.
  const auto lines = testing::readLines(dir / "run" / "metrics.csv");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1], "20,1,\"left, \"\"big\"\" hand\",0,1.5,10,1,0.250,1,2,");
  EXPECT_EQ(lines[2], "20,2,right,1,-3,20,0,0.500,,4,5");
  const CsvTable metrics = readRunLog(dir / "run", RunLog::Metrics);
  ASSERT_EQ(metrics.rowCount(), 3u);
  EXPECT_EQ(metrics.field(0, metrics.column("behaviour")), kCommaName);
  EXPECT_EQ(metrics.line(2), 4);
  EXPECT_EQ(*metrics.numbers("reward/a"), (std::vector<double>{1, 0.125}));

  // The series: per-behaviour keys, term columns a behaviour lacks left out, eval unsuffixed.
  const auto series = readRunMetricSeries(dir / "run");
  const auto left = seriesOf(series, "rollout/ep_return/" + kCommaName);
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[1].value, 2.5);
  EXPECT_EQ(left[1].step, 40);
  EXPECT_EQ(left[1].episode, 3);
  EXPECT_EQ(seriesOf(series, "reward/c/right").size(), 1u);
  EXPECT_TRUE(seriesOf(series, "reward/c/" + kCommaName).empty());
  EXPECT_EQ(seriesOf(series, "train/entropy/right").front().value, -0.5);
  EXPECT_EQ(seriesOf(series, "train/loss/" + kCommaName).front().episode, 2);  // the two ended at step 20
  const auto eval = seriesOf(series, "eval/success_rate");
  ASSERT_EQ(eval.size(), 1u);
  EXPECT_EQ(eval[0].value, 0.5);
  EXPECT_EQ(eval[0].episode, 3);

  // The study aggregate reads the same folder through the same reader.
  EXPECT_EQ(*readRunMetric(dir / "run", {"r", MetricSource::MetricsMean, "return"}), (1.5 - 3 + 2.5) / 3);
  EXPECT_EQ(*readRunMetric(dir / "run", {"s", MetricSource::MetricsSum, "reward/b"}), 6);
  EXPECT_EQ(*readRunMetric(dir / "run", {"e", MetricSource::EvalLast, "success_rate"}), 0.5);
}

TEST(RunLogReader, SkipsATornLastLineAndNamesTheLineOfAMalformedRow) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "run");
  writeFileAtomically(dir / "run" / "eval.csv", "step,mean_return,std_return,mean_length\n10,1,0,5\n20,2,0");
  const CsvTable eval = readRunLog(dir / "run", RunLog::Eval);
  EXPECT_EQ(eval.rowCount(), 1u);
  EXPECT_EQ(seriesOf(readRunMetricSeries(dir / "run"), "eval/mean_return").size(), 1u);

  // Too few fields, an unclosed quote, a word for a number: each names file and line.
  const auto expectError = [&](const std::string& text, const std::string& where) {
    writeFileAtomically(dir / "run" / "eval.csv", text);
    try {
      readRunMetricSeries(dir / "run");
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("eval.csv:" + where), std::string::npos) << e.what();
    }
  };
  expectError("step,mean_return,std_return,mean_length\n10,1,0,5\n20,2\n30,1,0,5\n", "3: expected 4 fields");
  expectError("step,mean_return,std_return,mean_length\n\n10,\"1,0,5\n", "3: a quoted field");
  expectError("step,mean_return,std_return,mean_length\n10,abc,0,5\n", "2:2: mean_return: 'abc' is not a number");
  expectError("step,std_return\n10,1\n", "1: the header has no 'mean_return' column");

  // Optional columns may be missing; a missing file is an empty log.
  writeFileAtomically(dir / "run" / "metrics.csv", "step,episode,behaviour,return,length,wall_time\n5,1,a,2,5,0.1\n");
  std::filesystem::remove(dir / "run" / "eval.csv");
  const auto series = readRunMetricSeries(dir / "run");
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].key, "rollout/ep_length");
  EXPECT_FALSE(readRunLog(dir / "run", RunLog::Train).exists());
}

TEST(RunLogReader, ReadsARealSessionsFolderForTheStudyAggregate) {
  ScratchDir dir;
  {
    // A trailing slash names the same folder.
    Session session(testing::catalog(), testing::configFromText(testing::catalog(), testing::smallRunYaml(800)),
                    (dir / "run").string() + "/");
    EXPECT_EQ(session.runDirectory().root().filename(), "run");
    session.start();
    session.wait();
    ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
  }

  // Every metrics.csv row is a point; the train.csv columns are the learner's statistics.
  const auto lines = testing::readLines(dir / "run" / "metrics.csv");
  const auto series = readRunMetricSeries(dir / "run/");
  const auto returns = seriesOf(series, "rollout/ep_return");
  ASSERT_EQ(returns.size(), lines.size() - 1);
  EXPECT_EQ(seriesOf(series, "reward/alive").size(), returns.size());
  EXPECT_EQ(seriesOf(series, "eval/mean_return").size(), 2u);  // steps 400 and 800
  EXPECT_FALSE(seriesOf(series, "train/learning_rate").empty());
  EXPECT_EQ(seriesOf(series, "train/learning_rate").size() + 1, testing::readLines(dir / "run" / "train.csv").size());

  // The study aggregate's metric and curve from the same rows.
  double sum = 0.0;
  for (const auto& p : returns) sum += p.value;
  EXPECT_DOUBLE_EQ(*readRunMetric(dir / "run", {"m", MetricSource::MetricsMean, "return"}), sum / returns.size());
  EXPECT_EQ(*readRunMetric(dir / "run", {"l", MetricSource::MetricsFinal, "return"}), returns.back().value);
  const auto curve = meanCurve({dir / "run"}, {"return", 4}, 800, StudySpread::TwoSigma);
  ASSERT_FALSE(curve.empty());
  EXPECT_EQ(curve.back().step, 800);
  EXPECT_EQ(curve.back().n, 1);
  EXPECT_TRUE(std::isfinite(curve.back().mean));
}

}  // namespace
}  // namespace dojo::core

namespace dojo::core {
namespace {

// Every scene and algorithm, plus "cartpole_comma": cartpole whose one behaviour is named
// `left, "big" hand`, so a real Session writes a name that needs CSV quoting.
const Catalog& commaNameCatalog() {
  static const Catalog filled = [] {
    Catalog c;
    scenes::registerAll(c.scenes);
    rl::registerAll(c.algorithms);
    SceneEntry entry = c.scenes.find("cartpole", {}, "scene");
    entry.id = "cartpole_comma";
    entry.createBatch = [entry](const ParamSet& params, int copies) -> std::unique_ptr<AgentBatchEnv> {
      std::vector<std::unique_ptr<Env>> envs;
      for (int i = 0; i < copies; ++i) envs.push_back(makeEnv(entry, params));
      return std::make_unique<VecEnv>(std::move(envs), "left, \"big\" hand");
    };
    c.scenes.add(entry);
    return c;
  }();
  return filled;
}

TEST(RunLogReader, ReadsARealSessionsBehaviourNameWithACommaAndQuotes) {
  ScratchDir dir;
  std::string yaml = testing::smallRunYaml(800);
  yaml.replace(yaml.find("id: cartpole"), 12, "id: cartpole_comma");
  {
    Session session(commaNameCatalog(), testing::configFromText(commaNameCatalog(), yaml), dir / "run");
    session.start();
    session.wait();
    ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
  }

  // The writer quoted the name; the reader gives it back whole, on every row.
  const CsvTable metrics = CsvTable::read(dir / "run" / "metrics.csv");
  const auto behaviour = metrics.requireColumn("behaviour");
  ASSERT_GT(metrics.rowCount(), 0u);
  for (std::size_t row = 0; row < metrics.rowCount(); ++row)
    EXPECT_EQ(metrics.field(row, behaviour), "left, \"big\" hand");

  // The plots' series and the study aggregate read the same rows as an ordinary run's.
  const auto series = readRunMetricSeries(dir / "run");
  const auto returns = seriesOf(series, "rollout/ep_return");
  ASSERT_EQ(returns.size(), metrics.rowCount());
  double sum = 0.0;
  for (const auto& p : returns) sum += p.value;
  EXPECT_DOUBLE_EQ(*readRunMetric(dir / "run", {"m", MetricSource::MetricsMean, "return"}), sum / returns.size());
  EXPECT_EQ(seriesOf(series, "eval/mean_return").size(), 2u);
}

}  // namespace
}  // namespace dojo::core
