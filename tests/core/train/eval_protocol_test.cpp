// The evaluation protocol: trainer.eval_set (parsed, validated with file/line/key errors, applied to
// the periodic evaluation only), the best evaluation by success rate, the Wilson interval against
// hand-computed bounds and the fixed, seeded episode sequence of `robodojo eval`.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/rng.h"
#include "core/train/episode_sequence_eval.h"
#include "core/train/eval_scene_overrides.h"
#include "core/train/restored_run.h"
#include "core/train/run_env.h"
#include "core/train/session.h"
#include "tests/core/train/test_scene_catalog.h"
#include "tests/core/train/train_test_support.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;
using testing::testSceneCatalog;

// PPO on curriculum_counting (4-step episodes, difficulty 1, items 5, no curriculum), with extra
// trainer lines.
std::string countingRun(const std::string& extraTrainer) {
  return "scene:\n  id: curriculum_counting\n  params: {episode_length: 4}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 16, batch_size: 16, n_epochs: 1}\n"
         "trainer:\n  seed: 3\n  steps: 64\n  n_envs: 2\n  eval_every: 32\n  eval_episodes: 4\n"
         "  checkpoint_every: 0\n  log_every: 0\n  record_best: false\n  record_latest: false\n" +
         extraTrainer;
}

std::string errorOf(const std::string& yaml, std::vector<ConfigOverride> overrides = {}) {
  try {
    testing::configFromText(testSceneCatalog(), yaml, std::move(overrides));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EvalSceneOverrides, ParsesPairsSeparatedBySemicolons) {
  const auto pairs = parseEvalSceneOverrides(" difficulty = 0.25 ;; scene.items=2; ", {});
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].key, "difficulty");
  EXPECT_EQ(pairs[0].value, "0.25");
  EXPECT_EQ(pairs[1].key, "scene.items");
  EXPECT_EQ(pairs[1].value, "2");
  EXPECT_TRUE(parseEvalSceneOverrides("", {}).empty());
  EXPECT_THROW(parseEvalSceneOverrides("difficulty", {}), InputError);
  EXPECT_THROW(parseEvalSceneOverrides("=3", {}), InputError);
}

TEST(EvalSceneOverrides, BadKeysAndValuesNameFileLineAndKey) {
  // An unknown scene key: the file, the line of trainer.eval_set, the key and a suggestion.
  const std::string unknown = errorOf(countingRun("  eval_set: 'difficuly=0.5'\n"));
  EXPECT_NE(unknown.find("test.yaml:17"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("trainer.eval_set: difficuly"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("difficulty"), std::string::npos) << unknown;
  // Out of range and malformed, from the file and from --set.
  EXPECT_NE(errorOf(countingRun("  eval_set: 'difficulty=2'\n")).find("trainer.eval_set: difficulty"),
            std::string::npos);
  const std::string flag = errorOf(countingRun(""), {{"trainer.eval_set", "items=zero", "--set"}});
  EXPECT_NE(flag.find("--set trainer.eval_set: items"), std::string::npos) << flag;
  EXPECT_NE(errorOf(countingRun(""), {{"eval_set", "items", "--set"}}).find("key=value"), std::string::npos);
  // A valid set resolves and is kept in the config.
  const RunConfig good = testing::configFromText(testSceneCatalog(), countingRun("  eval_set: 'difficulty=0.25'\n"));
  EXPECT_EQ(good.trainerConfig().evalSet, "difficulty=0.25");
  EXPECT_DOUBLE_EQ(withEvalSceneOverrides(good).scene.number("difficulty"), 0.25);
  EXPECT_DOUBLE_EQ(good.scene.number("difficulty"), 1.0);
}

TEST(EvalSceneOverrides, PeriodicEvaluationRunsOnTheEvalSetWhileTrainingDoesNot) {
  // Per step the reward is difficulty + 0.1·items: 1.5 in training (d = 1, items = 5), 0.75 in
  // evaluation (d = 0.25), so 4-step episodes return 6 and 3.
  ScratchDir dir;
  const RunConfig config = testing::configFromText(testSceneCatalog(), countingRun("  eval_set: 'difficulty=0.25'\n"));
  Session session(testSceneCatalog(), config, dir / "run");
  session.start();
  session.wait();
  ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
  const auto eval = testing::readLines(dir / "run" / "eval.csv");
  ASSERT_EQ(eval.size(), 3u);
  EXPECT_EQ(eval[0], "step,mean_return,std_return,mean_length,success_rate");
  EXPECT_EQ(eval[1].substr(0, eval[1].find(',', 3) + 1), "32,3,");
  const auto metrics = testing::readLines(dir / "run" / "metrics.csv");
  ASSERT_GE(metrics.size(), 2u);
  EXPECT_NE(metrics[1].find(",6,4,"), std::string::npos) << metrics[1];  // return 6, length 4
}

TEST(BestEvaluation, SuccessRateFirstThenReturn) {
  EvalResult a{.meanReturn = 10, .definesSuccess = true, .successRate = 0.5};
  EvalResult b{.meanReturn = 1, .definesSuccess = true, .successRate = 0.6};
  EXPECT_TRUE(isBetterEvaluation(a, std::nullopt));
  EXPECT_TRUE(isBetterEvaluation(b, a));  // higher success, lower return
  EXPECT_FALSE(isBetterEvaluation(a, b));
  EvalResult c = b;
  c.meanReturn = 2;
  EXPECT_TRUE(isBetterEvaluation(c, b));   // same success: return decides
  EXPECT_FALSE(isBetterEvaluation(b, b));  // equal is not better
  EvalResult d{.meanReturn = 3}, e{.meanReturn = 2};
  EXPECT_TRUE(isBetterEvaluation(d, e));  // no success defined: return only
}

TEST(WilsonInterval, MatchesHandComputedBounds) {
  // 7 of 10, z = 1.959964, z² = 3.841459: centre (0.7 + 0.192073)/1.384146 = 0.644494, half-width
  // 1.959964·sqrt(0.021 + 0.009604)/1.384146 = 0.247715, so [0.396778, 0.892209].
  const ProportionInterval seven = wilsonInterval(7, 10);
  EXPECT_NEAR(seven.low, 0.396778, 1e-6);
  EXPECT_NEAR(seven.high, 0.892209, 1e-6);
  // 0 of 20: [0, z²/(n + z²)] = [0, 3.841459/23.841459].
  const ProportionInterval none = wilsonInterval(0, 20);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 3.841459 / 23.841459, 1e-7);
  // 100 of 100 mirrors it; 50 of 100 is symmetric about 0.5: [0.40383, 0.59617].
  EXPECT_NEAR(wilsonInterval(100, 100).low, 100.0 / 103.841459, 1e-7);
  EXPECT_DOUBLE_EQ(wilsonInterval(100, 100).high, 1.0);
  EXPECT_NEAR(wilsonInterval(50, 100).low, 0.403832, 1e-6);
  EXPECT_NEAR(wilsonInterval(50, 100).high, 0.596168, 1e-6);
  EXPECT_THROW(wilsonInterval(3, 0), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(4, 3), std::invalid_argument);
}

TEST(EpisodeSequence, SameEpisodesForEveryPolicyAndSeed) {
  // Two different policies (PPO trained from two seeds) meet the same sequence: in
  // curriculum_counting success is u ≥ 0.8·d with u the first draw of the episode's reset seed,
  // whatever the actions, so the successes are known by hand from sequenceEpisodeSeed.
  ScratchDir dir;
  std::vector<std::vector<bool>> runs;
  for (const char* seed : {"3", "11"}) {
    RunConfig config = testing::configFromText(testSceneCatalog(), countingRun(""),
                                               {{"trainer.seed", seed, "--set"}, {"trainer.eval_every", "0", "--set"}});
    const auto folder = dir / (std::string("run") + seed);
    Session session(testSceneCatalog(), config, folder);
    session.start();
    session.wait();
    RestoredRun run = restoreRun(testSceneCatalog(), folder);
    RunConfig oneCopy = run.config;  // as robodojo eval: one copy, agent 0 plays episode k
    oneCopy.trainer.set("n_envs", 1LL);
    Evaluator evaluator([&] { return makeEvaluationEnv(testSceneCatalog(), oneCopy); });
    const EpisodeSequenceResult result = evaluateEpisodeSequence(evaluator, run.learnerPointers(), 30, 77);
    ASSERT_EQ(result.returns.size(), 30u);
    EXPECT_TRUE(result.definesSuccess);
    for (double r : result.returns) EXPECT_DOUBLE_EQ(r, 6.0);
    EXPECT_DOUBLE_EQ(result.sdReturn, 0.0);
    long long expected = 0;
    for (int k = 0; k < 30; ++k) {
      Rng draw(sequenceEpisodeSeed(77, k));
      const bool success = draw.uniform() >= 0.8;
      EXPECT_EQ(result.successes[static_cast<std::size_t>(k)], success) << "episode " << k;
      expected += success ? 1 : 0;
    }
    EXPECT_EQ(result.successCount, expected);
    EXPECT_DOUBLE_EQ(result.successInterval.low, wilsonInterval(expected, 30).low);
    runs.push_back(result.successes);
  }
  EXPECT_EQ(runs[0], runs[1]);
}

}  // namespace
}  // namespace dojo::core
