// Study files, grid expansion, aggregation against hand-computed values, and a small study run
// end to end: parallel, resumable, skipping finished runs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/train/run_directory.h"
#include "core/train/study.h"
#include "core/train/study_aggregate.h"
#include "core/train/study_file.h"
#include "core/train/study_plan.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;

// A study of fast cartpole runs: PPO and DQN cells (plus `extra` top-level YAML).
std::string tinyStudy(const std::string& extra = "") {
  return "name: tiny\n"
         "seeds: [3, 4]\n"
         "base:\n"
         "  scene: {id: cartpole, params: {max_episode_steps: 60}}\n"
         "  trainer: {steps: 1200, n_envs: 2, eval_every: 400, eval_episodes: 2, checkpoint_every: 400, "
         "keep_checkpoints: 5, log_every: 0}\n"
         "axes:\n"
         "  method:\n"
         "    ppo: {algorithm: ppo, set: {n_steps: 32, batch_size: 32, n_epochs: 2, algorithm.learning_rate: 0.001}}\n"
         "    dqn: {algorithm: dqn, set: {learning_starts: 100, buffer_size: 2000, net_arch: [32, 32]}}\n" +
         extra;
}

StudyFile parse(const std::string& text) { return parseStudyText(text, "study.yaml", {}); }

StudyPlan plan(const std::string& text) { return planStudy(testing::catalog(), parse(text), {}); }

// The InputError a study text raises, parsing and planning it.
InputError errorOf(const std::string& text) {
  try {
    plan(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "none");
}

TEST(StudyFile, ParsesSeedsAxesLevelsAndMetrics) {
  const StudyFile f =
      parse(tinyStudy("metrics:\n  - {name: goals, source: metrics_sum, column: reward/goal}\nspread: 2sem\n"));
  EXPECT_EQ(f.name, "tiny");
  EXPECT_EQ(f.seeds, (std::vector<long long>{3, 4}));
  ASSERT_EQ(f.axes.size(), 1u);
  EXPECT_EQ(f.axes[0].name, "method");
  ASSERT_EQ(f.axes[0].levels.size(), 2u);
  EXPECT_EQ(f.axes[0].levels[1].name, "dqn");
  // dqn's overrides: algorithm.id first, then the set entries in file order (sequences as flow YAML).
  const auto& dqn = f.axes[0].levels[1].overrides;
  ASSERT_EQ(dqn.size(), 4u);
  EXPECT_EQ(dqn[0].key, "algorithm.id");
  EXPECT_EQ(dqn[0].value, "dqn");
  EXPECT_EQ(dqn[0].where.line, 9);
  EXPECT_EQ(dqn[3].key, "net_arch");
  EXPECT_EQ(dqn[3].value, "[32, 32]");
  // The inline base became located overrides too.
  EXPECT_EQ(f.base.front().key, "scene.id");
  EXPECT_EQ(f.base.front().where.line, 4);
  // Default metrics first, then the listed one.
  ASSERT_EQ(f.metrics.size(), defaultStudyMetrics().size() + 1);
  EXPECT_EQ(f.metrics.back().name, "goals");
  EXPECT_EQ(f.metrics.back().source, MetricSource::MetricsSum);
  EXPECT_EQ(f.metrics.back().column, "reward/goal");
  EXPECT_EQ(f.spread, StudySpread::TwoSem);
}

TEST(StudyFile, SeedCountMeansOneToN) {
  const StudyFile f = parse("seeds: 3\nbase: {scene: {id: cartpole}}\n");
  EXPECT_EQ(f.seeds, (std::vector<long long>{1, 2, 3}));
  EXPECT_TRUE(f.axes.empty());
}

TEST(StudyFile, PlaceholdersExpand) {
  const StudyFile f =
      parseStudyText("seeds: 1\naxes:\n  maze:\n    m1: {set: {scene.maze_file: '${resources}/mazes/a.txt'}}\n",
                     "s.yaml", "/studies", "/res");
  EXPECT_EQ(f.axes[0].levels[0].overrides[0].value, "\"/res/mazes/a.txt\"");
  // Plain scalars stay plain; quoted ones stay quoted so the resolver reads them as strings.
  const StudyFile g = parse("seeds: 1\naxes:\n  a:\n    x: {set: {p: 1e-3, q: \"a #b\", r: plain}}\n");
  EXPECT_EQ(g.axes[0].levels[0].overrides[0].value, "1e-3");
  EXPECT_EQ(g.axes[0].levels[0].overrides[1].value, "\"a #b\"");
  EXPECT_EQ(g.axes[0].levels[0].overrides[2].value, "plain");
}

TEST(StudyFile, StructureErrorsNameLineAndKey) {
  struct Case {
    std::string text, file_line_key, message;
  };
  const std::vector<Case> cases = {
      {"seed: 3\n", "study.yaml:1:1: seed", "did you mean 'seeds'?"},
      {"seeds: 0\n", "study.yaml:1:8: seeds", "out of range"},
      {"seeds: [1, 1]\n", "study.yaml:1:12: seeds", "given twice"},
      {"seeds: [1, x]\n", "study.yaml:1:12: seeds", "expected an integer"},
      {"seeds: 2\naxes:\n  m:\n    a: {algoritm: ppo}\n", "study.yaml:4:9: axes.m.a.algoritm",
       "did you mean 'algorithm'?"},
      {"seeds: 2\naxes:\n  m:\n    a b: {}\n", "study.yaml:4:5: axes.m", "not a valid name"},
      {"seeds: 2\nbase: {trainr: {steps: 1}}\n", "study.yaml:2:8: base.trainr", "did you mean 'trainer'?"},
      {"seeds: 2\nmetrics:\n  - {source: sumary, column: x}\n", "study.yaml:3:14: metrics[0].source",
       "did you mean 'summary'?"},
      {"seeds: 2\nspread: 2sigmas\n", "study.yaml:2:9: spread", "did you mean '2sigma'?"},
      {"seeds: 2\nbase_config: nowhere.yaml\n", "study.yaml:2:14: base_config", "cannot read run config"},
      {"seeds: [1\n", "study.yaml:", "invalid YAML"},
  };
  for (const auto& c : cases) {
    try {
      parse(c.text);
      ADD_FAILURE() << "no error for:\n" << c.text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(c.file_line_key, 0), 0u) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << what;
    }
  }
}

TEST(StudyPlan, OverrideErrorsPointAtTheirLine) {
  // An unknown parameter in a level's set, on line 9.
  std::string text = tinyStudy();
  text.replace(text.find("learning_starts"), 15, "learnin_starts");
  InputError e = errorOf(text);
  EXPECT_EQ(e.where().file, "study.yaml");
  EXPECT_EQ(e.where().line, 9);
  EXPECT_EQ(e.where().key, "axes.method.dqn.set.learnin_starts");
  EXPECT_NE(e.message().find("did you mean 'learning_starts'?"), std::string::npos) << e.what();

  // A bad value in the base, an unknown algorithm, and an algorithm that cannot act in the scene.
  e = errorOf("seeds: 1\nbase:\n  scene: {id: cartpole}\n  trainer: {steps: many}\n");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().key, "base.trainer.steps");
  e = errorOf("seeds: 1\nbase: {scene: {id: cartpole}}\naxes:\n  m:\n    x: {algorithm: ppq}\n");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_NE(e.message().find("did you mean 'ppo'?"), std::string::npos) << e.what();
  e = errorOf("seeds: 1\nbase: {scene: {id: cartpole}}\naxes:\n  m:\n    x: {algorithm: sac}\n");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_NE(e.message().find("cannot act"), std::string::npos) << e.what();
  // The study owns trainer.seed; no scene at all names the cell.
  e = errorOf("seeds: 1\nbase: {scene: {id: cartpole}, trainer: {seed: 3}}\n");
  EXPECT_EQ(e.where().key, "base.trainer.seed");
  e = errorOf("seeds: 1\naxes:\n  m:\n    a: {algorithm: ppo}\n");
  EXPECT_EQ(e.where().key, "cell a scene.id");
}

TEST(StudyPlan, GridIsTheProductOfAxesTimesSeeds) {
  const StudyPlan p = plan(
      "seeds: [1, 2]\n"
      "base: {scene: {id: cartpole}, algorithm: {id: ppo}, trainer: {steps: 1000}}\n"
      "axes:\n"
      "  lr:\n"
      "    slow: {set: {learning_rate: 1.0e-4}}\n"
      "    fast: {set: {learning_rate: 1.0e-2}}\n"
      "  gamma:\n"
      "    g90: {set: {gamma: 0.9}}\n"
      "    g95: {set: {gamma: 0.95}}\n"
      "    g99: {set: {gamma: 0.99}}\n");
  ASSERT_EQ(p.cells.size(), 6u);
  ASSERT_EQ(p.runs.size(), 12u);
  // Last axis fastest; names joined with "__".
  EXPECT_EQ(p.cells[0].name, "slow__g90");
  EXPECT_EQ(p.cells[2].name, "slow__g99");
  EXPECT_EQ(p.cells[3].name, "fast__g90");
  EXPECT_EQ(p.cells[5].levels, (std::vector<std::string>{"fast", "g99"}));
  EXPECT_DOUBLE_EQ(p.cells[4].config.algorithm.number("learning_rate"), 1e-2);
  EXPECT_DOUBLE_EQ(p.cells[4].config.algorithm.number("gamma"), 0.95);
  EXPECT_EQ(p.cells[4].config.trainerConfig().steps, 1000);
  // Runs: cell-major, seeds in order, each with its own folder and seed.
  EXPECT_EQ(p.runs[3].cell, 1);
  EXPECT_EQ(p.runs[3].seed, 2);
  EXPECT_EQ(p.runs[3].folder, std::filesystem::path("runs/slow__g95/seed2"));
  EXPECT_EQ(p.runConfig(p.runs[3]).trainerConfig().seed, 2);
  EXPECT_EQ(p.runConfig(p.runs[2]).trainerConfig().seed, 1);
}

TEST(StudyPlan, ConfigFilesLayerUnderTheSetOverrides) {
  ScratchDir dir;
  // Layers: the level's config file, then the inline base, then the level's set.
  writeFileAtomically(
      dir / "ppo.yaml",
      "algorithm:\n  id: ppo\n  params: {gamma: 0.9, n_steps: 64}\ntrainer: {steps: 500, n_envs: 2, seed: 9}\n");
  writeFileAtomically(dir / "s.yaml",
                      "seeds: 1\nbase: {scene: {id: cartpole}, trainer: {n_envs: 3}}\naxes:\n  m:\n    p: {config: "
                      "ppo.yaml, set: {gamma: 0.8}}\n");
  const StudyPlan p = planStudy(testing::catalog(), readStudyFile(dir / "s.yaml"), {});
  EXPECT_EQ(p.cells[0].config.algorithmId, "ppo");
  EXPECT_DOUBLE_EQ(p.cells[0].config.algorithm.number("gamma"), 0.8);
  EXPECT_DOUBLE_EQ(p.cells[0].config.algorithm.number("n_steps"), 64);
  EXPECT_EQ(p.cells[0].config.trainerConfig().steps, 500);
  EXPECT_EQ(p.cells[0].config.trainerConfig().nEnvs, 3);
  EXPECT_EQ(p.cells[0].config.trainerConfig().seed, 1);  // a config file's seed gives way to `seeds`

  // A bad key in the config file is reported in that file.
  writeFileAtomically(dir / "ppo.yaml", "algorithm:\n  id: ppo\n  params: {gama: 0.9}\n");
  try {
    planStudy(testing::catalog(), readStudyFile(dir / "s.yaml"), {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (dir / "ppo.yaml").string());
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.message().find("did you mean 'gamma'?"), std::string::npos) << e.what();
  }
}

TEST(StudyAggregate, MeanAndTwoSigma) {
  // 1, 2, 3: mean 2, sample σ 1 → ± 2; as standard error 2/√3.
  MetricStats s = meanAndSpread({1, 2, 3}, StudySpread::TwoSigma);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.spread, 2.0);
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(meanAndSpread({1, 2, 3}, StudySpread::TwoSem).spread, 2.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(meanAndSpread({5}, StudySpread::TwoSigma).spread, 0.0);
  EXPECT_EQ(meanAndSpread({}, StudySpread::TwoSigma).n, 0);
}

// A fabricated finished run: summary.json, metrics.csv and eval.csv with the given values.
void fakeRun(const std::filesystem::path& dir, double wall, const std::vector<double>& returns,
             const std::vector<double>& evals, const char* status = "finished") {
  std::filesystem::create_directories(dir);
  writeFileAtomically(dir / "summary.json",
                      std::string("{\"status\":\"") + status + "\",\"steps\":100,\"episodes\":" +
                          std::to_string(returns.size()) + ",\"wall_time\":" + std::to_string(wall) +
                          ",\"last_eval\":{\"mean_return\":" + std::to_string(evals.back()) + "}}\n");
  std::string metrics = "step,episode,behaviour,agent,return,length,wall_time,reward/goal\n";
  for (std::size_t i = 0; i < returns.size(); ++i)
    metrics += std::to_string(10 * (i + 1)) + "," + std::to_string(i + 1) + ",\"a,b\",0," + std::to_string(returns[i]) +
               ",10,0.1," + (i % 2 == 0 ? "1" : "") + "\n";
  writeFileAtomically(dir / "metrics.csv", metrics + "999,torn");
  std::string eval = "step,mean_return,std_return,mean_length\n";
  for (std::size_t i = 0; i < evals.size(); ++i)
    eval += std::to_string(50 * (i + 1)) + "," + std::to_string(evals[i]) + ",0,10\n";
  writeFileAtomically(dir / "eval.csv", eval);
}

TEST(StudyAggregate, MatchesHandComputedValuesFromRunFolders) {
  ScratchDir dir;
  const StudyPlan p = plan(
      "seeds: [1, 2, 3]\nbase: {scene: {id: cartpole}, algorithm: {id: ppo}, trainer: {steps: 100}}\n"
      "axes:\n  m:\n    a: {}\n    b: {}\n"
      "metrics:\n  - {name: goals, source: metrics_sum, column: reward/goal}\n"
      "  - {name: last_return, source: metrics_final, column: return}\n"
      "  - {name: mean_return, source: metrics_mean, column: return}\n"
      "  - {name: nested, source: summary, column: last_eval.mean_return}\n"
      "  - {name: missing, source: metrics_sum, column: nope}\n");
  // Cell a: three finished seeds. Cell b: one finished, one still running, one absent.
  fakeRun(dir / "runs/a/seed1", 1.0, {1, 2, 3}, {10, 30});
  fakeRun(dir / "runs/a/seed2", 2.0, {2, 4}, {20, 10});
  fakeRun(dir / "runs/a/seed3", 3.0, {6, 6, 6, 6}, {40, 60});
  fakeRun(dir / "runs/b/seed1", 5.0, {1}, {7});
  fakeRun(dir / "runs/b/seed2", 9.0, {100}, {100}, "interrupted");

  const StudyAggregate agg = writeStudyResults(p, dir.path());
  ASSERT_EQ(agg.cells.size(), 2u);
  const auto index = [&](const std::string& name) {
    for (std::size_t m = 0; m < agg.metrics.size(); ++m)
      if (agg.metrics[m].name == name) return m;
    ADD_FAILURE() << name;
    return std::size_t{0};
  };
  const CellAggregate& a = agg.cells[0];
  EXPECT_EQ(a.finishedRuns, 3);
  EXPECT_EQ(a.plannedRuns, 3);
  // final eval: 30, 10, 60 → mean 33.333, σ = sqrt(((−3.333)² + (−23.333)² + 26.667²)/2) = 25.166.
  EXPECT_NEAR(a.metrics[index("final_eval_return")].mean, 100.0 / 3.0, 1e-9);
  EXPECT_NEAR(a.metrics[index("final_eval_return")].spread, 2.0 * 25.16611478, 1e-6);
  // best eval: 30, 20, 60 → mean 36.667, σ = sqrt((44.44 + 277.78 + 544.44)/2) = 20.817.
  EXPECT_NEAR(a.metrics[index("best_eval_return")].mean, 110.0 / 3.0, 1e-9);
  EXPECT_NEAR(a.metrics[index("best_eval_return")].spread, 2.0 * 20.81665999, 1e-6);
  // compute time 1, 2, 3 → 2 ± 2; episodes 3, 2, 4 → 3 ± 2.
  EXPECT_DOUBLE_EQ(a.metrics[index("compute_time_s")].mean, 2.0);
  EXPECT_DOUBLE_EQ(a.metrics[index("compute_time_s")].spread, 2.0);
  EXPECT_DOUBLE_EQ(a.metrics[index("episodes")].mean, 3.0);
  // goals (1 on every other episode): 2, 1, 2; last return 3, 4, 6; mean return 2, 3, 6.
  EXPECT_NEAR(a.metrics[index("goals")].mean, 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.metrics[index("last_return")].mean, 13.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.metrics[index("mean_return")].mean, 11.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.metrics[index("nested")].mean, 100.0 / 3.0, 1e-4);
  EXPECT_EQ(a.metrics[index("missing")].n, 0);
  // Cell b: only the finished run counts.
  EXPECT_EQ(agg.cells[1].finishedRuns, 1);
  EXPECT_DOUBLE_EQ(agg.cells[1].metrics[index("final_eval_return")].mean, 7.0);
  EXPECT_DOUBLE_EQ(agg.cells[1].metrics[index("final_eval_return")].spread, 0.0);

  // The files: CSV columns and values, a Markdown row, a curve per cell.
  const auto csv = testing::readLines(dir / "aggregate.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("cell,m,runs,final_eval_return_mean,final_eval_return_pm,final_eval_return_n,", 0), 0u)
      << csv[0];
  EXPECT_EQ(csv[2].rfind("b,b,1,7,0,1,", 0), 0u) << csv[2];
  const std::string md = readWholeFile(dir / "aggregate.md");
  EXPECT_NE(md.find("| a | a | 3/3 | 33.33 ± 50.33 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| n/a |"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir / "curves/a.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "curves/b.csv"));

  // Viewers read the files back: the same table, and curve points.
  const StudyAggregate back = readAggregateCsv(dir / "aggregate.csv");
  EXPECT_EQ(back.axes, (std::vector<std::string>{"m"}));
  ASSERT_EQ(back.metrics.size(), agg.metrics.size());
  EXPECT_EQ(back.metrics[index("goals")].name, "goals");
  ASSERT_EQ(back.cells.size(), 2u);
  EXPECT_EQ(back.cells[1].levels, (std::vector<std::string>{"b"}));
  EXPECT_EQ(back.cells[0].finishedRuns, 3);
  EXPECT_DOUBLE_EQ(back.cells[0].metrics[index("final_eval_return")].mean, a.metrics[index("final_eval_return")].mean);
  EXPECT_DOUBLE_EQ(back.cells[0].metrics[index("final_eval_return")].spread,
                   a.metrics[index("final_eval_return")].spread);
  EXPECT_EQ(back.cells[0].metrics[index("missing")].n, 0);
  EXPECT_TRUE(std::isnan(back.cells[0].metrics[index("missing")].mean));
  const auto curve = readCurveCsv(dir / "curves/a.csv");
  ASSERT_FALSE(curve.empty());
  EXPECT_EQ(curve.back().step, 100);
  EXPECT_EQ(curve.back().n, 3);
  writeFileAtomically(dir / "bad.csv", "cell,runs,x_mean,x_pm,x_n\na,3,1,2\n");
  EXPECT_THROW(readAggregateCsv(dir / "bad.csv"), InputError);
  EXPECT_THROW(readCurveCsv(dir / "aggregate.csv"), InputError);
}

TEST(StudyAggregate, MeanCurveBinsCarriesForwardAndAverages) {
  ScratchDir dir;
  // Episodes end at steps 10, 20, 30, ... (one per 10 steps); 4 bins over 100 steps.
  fakeRun(dir / "r1", 1, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, {0});
  fakeRun(dir / "r2", 1, {3}, {0});
  const auto points = meanCurve({dir / "r1", dir / "r2"}, {"return", 4}, 100, StudySpread::TwoSigma);
  ASSERT_EQ(points.size(), 4u);
  // Bin 1 (steps 1..25): r1 mean(1, 2) = 1.5, r2 3 → mean 2.25, σ = 1.0607.
  EXPECT_EQ(points[0].step, 25);
  EXPECT_DOUBLE_EQ(points[0].mean, 2.25);
  EXPECT_NEAR(points[0].hi - points[0].mean, 2.0 * std::sqrt(1.125), 1e-12);
  EXPECT_EQ(points[0].n, 2);
  // Bin 4 (steps 76..100): r1 mean(8, 9, 10) = 9, r2 carried forward 3 → 6.
  EXPECT_EQ(points[3].step, 100);
  EXPECT_DOUBLE_EQ(points[3].mean, 6.0);
}

// The gym study's curves: x = episodes, each run's 3-episode running mean at the bin's last episode,
// ± 1σ over the runs; a run has no value past its last episode.
TEST(StudyAggregate, EpisodeCurveOfRunningMeansWithOneSigmaBands) {
  ScratchDir dir;
  fakeRun(dir / "r1", 1, {1, 2, 3, 4, 5, 6}, {0});
  fakeRun(dir / "r2", 1, {3, 3, 3}, {0});
  StudyCurve curve{"return", 2};
  curve.x = CurveAxis::Episodes;
  curve.window = 3;
  const auto points = meanCurve({dir / "r1", dir / "r2"}, curve, 1000, StudySpread::OneSigma);
  ASSERT_EQ(points.size(), 2u);
  // Bin 1 ends at episode 3: r1 mean(1, 2, 3) = 2, r2 3 → 2.5 ± σ(2, 3) = 0.7071.
  EXPECT_EQ(points[0].step, 3);
  EXPECT_DOUBLE_EQ(points[0].mean, 2.5);
  EXPECT_NEAR(points[0].hi - points[0].mean, std::sqrt(0.5), 1e-12);
  EXPECT_EQ(points[0].n, 2);
  // Bin 2 ends at episode 6: only r1 has it, mean(4, 5, 6) = 5.
  EXPECT_EQ(points[1].step, 6);
  EXPECT_DOUBLE_EQ(points[1].mean, 5.0);
  EXPECT_EQ(points[1].n, 1);
  EXPECT_DOUBLE_EQ(meanAndSpread({1, 2, 3}, StudySpread::OneSigma).spread, 1.0);
}

// `seeds: N` on a level runs that cell with the study's first N seeds only; the curve keys parse
// and bad values name their key.
TEST(StudyPlan, LevelSeedsLimitTheCellsRuns) {
  const StudyPlan p = plan(
      "seeds: [4, 5, 6]\n"
      "base: {scene: {id: cartpole}, algorithm: {id: ppo}, trainer: {steps: 1000}}\n"
      "axes:\n"
      "  m:\n"
      "    all: {set: {learning_rate: 1.0e-4}}\n"
      "    few: {set: {learning_rate: 1.0e-3}, seeds: 1}\n"
      "curve: {x: episodes, window: 100}\n"
      "spread: 1sigma\n");
  ASSERT_EQ(p.runs.size(), 4u);
  EXPECT_EQ(p.runs[3].cell, 1);
  EXPECT_EQ(p.runs[3].seed, 4);
  EXPECT_EQ(p.file.curve.x, CurveAxis::Episodes);
  EXPECT_EQ(p.file.curve.window, 100);
  EXPECT_EQ(p.file.spread, StudySpread::OneSigma);
  try {
    parse("seeds: 1\naxes:\n  m:\n    a: {seeds: 0}\n");
    FAIL() << "seeds: 0 on a level was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "axes.m.a.seeds");
  }
  try {
    parse("seeds: 1\ncurve: {x: epsiodes}\n");
    FAIL() << "an unknown curve axis was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "curve.x");
    EXPECT_NE(std::string(e.what()).find("episodes"), std::string::npos);
  }
}

TEST(StudyRunner, RefusesRunFoldersMadeWithAnotherConfig) {
  ScratchDir dir;
  const StudyPlan p = plan(tinyStudy());
  std::filesystem::create_directories(dir / "runs/ppo/seed3");
  writeFileAtomically(dir / "runs/ppo/seed3/config.yaml", "something else\n");
  try {
    StudyRunner runner(testing::catalog(), p, dir.path(), 1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("different config"), std::string::npos) << e.what();
  }
}

TEST(StudyRunner, KeepsRunFoldersWhoseConfigOnlyLacksKeysAtTheirDefaults) {
  // A run made before a key existed (here trainer.tensorboard, at its default) still belongs to the
  // plan; the same run with another learning rate does not.
  ScratchDir dir;
  const StudyPlan p = plan(tinyStudy());
  const StudyRun& run = p.runs.front();
  std::string yaml = p.runConfig(run).toYaml();
  const auto line = yaml.find("  tensorboard: false\n");
  ASSERT_NE(line, std::string::npos) << yaml;
  yaml.erase(line, std::string("  tensorboard: false\n").size());
  std::filesystem::create_directories(dir / run.folder);
  writeFileAtomically(dir / run.folder / "config.yaml", yaml);
  EXPECT_NO_THROW(StudyRunner(testing::catalog(), p, dir.path(), 1));

  const auto rate = yaml.find("learning_rate: ") + std::string("learning_rate: ").size();
  ASSERT_GT(rate, std::string("learning_rate: ").size());
  yaml.replace(rate, yaml.find('\n', rate) - rate, "0.000123");
  writeFileAtomically(dir / run.folder / "config.yaml", yaml);
  EXPECT_THROW(StudyRunner(testing::catalog(), p, dir.path(), 1), InputError);
}

// Runs a study to the end and returns the reports.
std::vector<StudyRunReport> runStudy(const StudyPlan& p, const std::filesystem::path& dir, int jobs) {
  std::vector<StudyRunReport> reports;
  StudyRunner runner(testing::catalog(), p, dir, jobs);
  runner.setRunCallback([&](const StudyRunReport& r) { reports.push_back(r); });
  runner.start();
  runner.wait();
  EXPECT_EQ(runner.progress().finished, runner.progress().total);
  EXPECT_EQ(runner.progress().failed, 0);
  return reports;
}

TEST(StudyRunner, SlowStudyRunsInParallelSkipsFinishedRunsAndResumesInterruptedOnes) {
  ScratchDir dir;
  const StudyPlan p = plan(tinyStudy());
  ASSERT_EQ(p.runs.size(), 4u);

  // First invocation: all four runs train, two at a time.
  auto reports = runStudy(p, dir.path(), 2);
  ASSERT_EQ(reports.size(), 4u);
  for (const auto& r : reports) EXPECT_EQ(r.outcome, StudyRunOutcome::Finished) << r.cell << " " << r.error;
  EXPECT_EQ(reports.back().done, 4);
  for (const char* run : {"runs/ppo/seed3", "runs/ppo/seed4", "runs/dqn/seed3", "runs/dqn/seed4"}) {
    EXPECT_TRUE(runFinished(dir / run)) << run;
    EXPECT_EQ(RunDirectory(dir / run).stepCheckpoints().size(), 3u) << run;
  }
  const auto seed4Metrics = testing::withoutWallTime(dir / "runs/dqn/seed4/metrics.csv");
  const auto seed4Eval = testing::withoutWallTime(dir / "runs/dqn/seed4/eval.csv");
  const StudyAggregate first = writeStudyResults(p, dir.path());
  EXPECT_EQ(first.cells[0].finishedRuns, 2);
  EXPECT_TRUE(std::filesystem::exists(dir / "aggregate.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "aggregate.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "study.json"));
  EXPECT_NE(readWholeFile(dir / "study.json").find("\"finished\":4"), std::string::npos);

  // Seeds are the runs' own: two seeds of one cell differ.
  EXPECT_NE(testing::withoutWallTime(dir / "runs/dqn/seed3/metrics.csv"), seed4Metrics);

  // Second invocation: everything is skipped.
  reports = runStudy(p, dir.path(), 2);
  for (const auto& r : reports) EXPECT_EQ(r.outcome, StudyRunOutcome::Skipped);

  // A run "killed" after its step-800 checkpoint: the last checkpoint and the summary are gone.
  std::filesystem::remove(dir / "runs/dqn/seed4/checkpoints/step_1200.ckpt");
  std::filesystem::remove(dir / "runs/dqn/seed4/summary.json");
  reports = runStudy(p, dir.path(), 2);
  int resumed = 0;
  for (const auto& r : reports) {
    if (r.cell == "dqn" && r.seed == 4) {
      EXPECT_EQ(r.outcome, StudyRunOutcome::Finished) << r.error;
      EXPECT_TRUE(r.resumed);
      ++resumed;
    } else {
      EXPECT_EQ(r.outcome, StudyRunOutcome::Skipped);
    }
  }
  EXPECT_EQ(resumed, 1);
  // Resuming reproduces the uninterrupted run's rows exactly.
  EXPECT_EQ(testing::withoutWallTime(dir / "runs/dqn/seed4/metrics.csv"), seed4Metrics);
  EXPECT_EQ(testing::withoutWallTime(dir / "runs/dqn/seed4/eval.csv"), seed4Eval);
  EXPECT_TRUE(runFinished(dir / "runs/dqn/seed4"));

  // A run killed before its first checkpoint starts over.
  std::filesystem::remove_all(dir / "runs/ppo/seed3/checkpoints");
  std::filesystem::remove(dir / "runs/ppo/seed3/summary.json");
  reports = runStudy(p, dir.path(), 1);
  for (const auto& r : reports) {
    if (r.cell == "ppo" && r.seed == 3) {
      EXPECT_FALSE(r.resumed);
    }
  }
  EXPECT_TRUE(runFinished(dir / "runs/ppo/seed3"));
}

TEST(StudyRunner, StopLeavesRunsResumable) {
  ScratchDir dir;
  std::string text = tinyStudy();
  text.replace(text.find("steps: 1200"), 11, "steps: 200000");
  const StudyPlan p = plan(text);
  StudyRunner runner(testing::catalog(), p, dir.path(), 2);
  runner.start();
  ASSERT_TRUE(
      testing::waitUntil([&] { return std::filesystem::exists(dir / "runs/ppo/seed3/checkpoints/step_400.ckpt"); }));
  runner.stop();
  runner.wait();
  const StudyProgress progress = runner.progress();
  EXPECT_EQ(progress.finished, 0);
  EXPECT_EQ(progress.interrupted, 4);
  EXPECT_FALSE(runFinished(dir / "runs/ppo/seed3"));
  EXPECT_FALSE(RunDirectory(dir / "runs/ppo/seed3").stepCheckpoints().empty());
  EXPECT_NE(readWholeFile(dir / "study.json").find("\"status\":\"interrupted\""), std::string::npos);
}

}  // namespace
}  // namespace dojo::core
