// RunningMeanStd and VecNormalize against direct computations; frozen statistics; clipping.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/binary_io.h"
#include "core/env/running_mean_std.h"
#include "core/env/vec_env.h"
#include "core/env/vec_normalize.h"
#include "test_envs.h"

namespace dojo::core {
namespace {

using testing::countingEnvs;

// Mean and population variance of every column of `samples` merged with the prior (0, 1, epsilon):
// what a single Chan merge gives, however the samples were split into batches.
struct Moments {
  Eigen::VectorXd mean, var;
  double count;
};
Moments expectedMoments(const Eigen::MatrixXd& samples, double epsilon = 1e-4) {
  const double n = static_cast<double>(samples.cols());
  const Eigen::VectorXd dataMean = samples.rowwise().mean();
  const Eigen::VectorXd dataVar = (samples.colwise() - dataMean).array().square().rowwise().mean();
  const double total = epsilon + n;
  Moments m;
  m.mean = dataMean * n / total;
  m.var = (Eigen::VectorXd::Constant(dataMean.size(), epsilon) + dataVar * n +
           dataMean.array().square().matrix() * epsilon * n / total) /
          total;
  m.count = total;
  return m;
}

TEST(RunningMeanStd, StartsAtZeroMeanUnitVarianceAndPseudoCount) {
  RunningMeanStd rms(3);
  EXPECT_EQ(rms.mean(), Eigen::Vector3d::Zero());
  EXPECT_EQ(rms.var(), Eigen::Vector3d::Ones());
  EXPECT_DOUBLE_EQ(rms.count(), 1e-4);
}

TEST(RunningMeanStd, BatchedUpdatesMatchOneMergeOfAllSamples) {
  Rng rng(4);
  Eigen::MatrixXd all(3, 0);
  RunningMeanStd rms(3);
  for (int batch : {1, 5, 17, 2, 40}) {
    Eigen::MatrixXd samples(3, batch);
    for (Eigen::Index j = 0; j < batch; ++j)
      samples.col(j) << rng.normal(2.0, 3.0), rng.uniform(-1, 1), rng.normal(-50.0, 0.1);
    rms.update(samples);
    Eigen::MatrixXd grown(3, all.cols() + batch);
    grown << all, samples;
    all = grown;
  }
  const Moments expected = expectedMoments(all);
  EXPECT_NEAR(rms.count(), expected.count, 1e-12);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(rms.mean()[k], expected.mean[k], 1e-9 * (1 + std::abs(expected.mean[k])));
    EXPECT_NEAR(rms.var()[k], expected.var[k], 1e-9 * (1 + expected.var[k]));
  }
  // With 65 samples the prior barely matters: close to the plain sample moments.
  const Eigen::VectorXd sampleMean = all.rowwise().mean();
  EXPECT_NEAR(rms.mean()[0], sampleMean[0], 1e-4);
}

TEST(RunningMeanStd, FloatSamplesAndSaveLoad) {
  RunningMeanStd rms(2);
  Eigen::MatrixXf samples(2, 3);
  samples << 1, 2, 3, -4, 0, 4;
  rms.update(samples);
  const Moments expected = expectedMoments(samples.cast<double>());
  EXPECT_NEAR(rms.mean()[0], expected.mean[0], 1e-12);
  EXPECT_NEAR(rms.var()[1], expected.var[1], 1e-12);

  BinaryWriter out;
  rms.save(out);
  RunningMeanStd copy(2);
  BinaryReader in(out.bytes(), "rms");
  copy.load(in);
  EXPECT_EQ(copy.mean(), rms.mean());
  EXPECT_EQ(copy.var(), rms.var());
  EXPECT_EQ(copy.count(), rms.count());
  RunningMeanStd wrongDim(3);
  BinaryReader again(out.bytes(), "rms");
  EXPECT_THROW(wrongDim.load(again), InputError);
}

// Steps a normalized VecEnv of counting envs and replays SB3's bookkeeping by hand from the inner
// (raw) batch, checking statistics, normalized observations and rewards after every step.
TEST(VecNormalize, StatisticsAndOutputsMatchADirectComputation) {
  NormalizeOptions options{.observation = true, .reward = true, .clipObs = 10.0, .clipReward = 10.0, .gamma = 0.9};
  VecNormalize env(std::make_unique<VecEnv>(countingEnvs({2, 3, 5}, 3.0f)), options);
  AgentBatch& inner = env.inner().batch(0);
  AgentBatch& outer = env.batch(0);
  env.reset(7);

  Eigen::MatrixXd seenObs = inner.observations.cast<double>();
  Eigen::MatrixXd seenReturns(1, 0);
  Eigen::VectorXd returns = Eigen::VectorXd::Zero(3);
  Rng rng(2);
  for (int step = 0; step < 30; ++step) {
    for (int i = 0; i < 3; ++i) outer.actions(0, i) = static_cast<float>(rng.uniform(-1, 1));
    env.step();
    // Observation statistics: every raw observation so far, in one merge.
    Eigen::MatrixXd grown(2, seenObs.cols() + 3);
    grown << seenObs, inner.observations.cast<double>();
    seenObs = grown;
    // Return statistics: γ-discounted returns, reset after an episode ends.
    returns = returns * 0.9 + inner.rewards.cast<double>();
    Eigen::MatrixXd grownReturns(1, seenReturns.cols() + 3);
    grownReturns << seenReturns, returns.transpose();
    seenReturns = grownReturns;

    const NormalizerStatistics stats = env.statistics(0);
    const Moments obsMoments = expectedMoments(seenObs);
    const Moments returnMoments = expectedMoments(seenReturns);
    ASSERT_NEAR(stats.obsCount, obsMoments.count, 1e-9);
    for (int k = 0; k < 2; ++k) {
      ASSERT_NEAR(stats.obsMean[k], obsMoments.mean[k], 1e-9);
      ASSERT_NEAR(stats.obsVar[k], obsMoments.var[k], 1e-9);
    }
    ASSERT_NEAR(stats.returnVar, returnMoments.var[0], 1e-9);
    ASSERT_NEAR(stats.returnCount, returnMoments.count, 1e-9);

    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 2; ++k) {
        const double z = (inner.observations(k, i) - stats.obsMean[k]) / std::sqrt(stats.obsVar[k] + 1e-8);
        ASSERT_FLOAT_EQ(outer.observations(k, i), static_cast<float>(std::clamp(z, -10.0, 10.0)));
        if (inner.terminated[i]) {
          const double zf = (inner.finalObservations(k, i) - stats.obsMean[k]) / std::sqrt(stats.obsVar[k] + 1e-8);
          ASSERT_FLOAT_EQ(outer.finalObservations(k, i), static_cast<float>(std::clamp(zf, -10.0, 10.0)));
        }
      }
      const double r = inner.rewards[i] / std::sqrt(stats.returnVar + 1e-8);
      ASSERT_FLOAT_EQ(outer.rewards[i], static_cast<float>(std::clamp(r, -10.0, 10.0)));
      // Raw values pass through untouched.
      ASSERT_EQ(outer.rawRewards[i], inner.rawRewards[i]);
      ASSERT_EQ(outer.terminated[i], inner.terminated[i]);
      if (inner.terminated[i] || inner.truncated[i]) returns[i] = 0.0;
    }
  }
}

TEST(VecNormalize, EpisodeSummariesStayUnnormalized) {
  NormalizeOptions options{.observation = true, .reward = true};
  VecNormalize normalized(std::make_unique<VecEnv>(countingEnvs({2, 3})), options);
  VecEnv plain(countingEnvs({2, 3}));
  normalized.reset(5);
  plain.reset(5);
  int summaries = 0;
  for (int step = 0; step < 12; ++step) {
    normalized.batch(0).actions << 0.3f, -0.7f;
    plain.batch(0).actions << 0.3f, -0.7f;
    normalized.step();
    plain.step();
    ASSERT_EQ(normalized.batch(0).finishedEpisodes.size(), plain.batch(0).finishedEpisodes.size());
    for (std::size_t e = 0; e < plain.batch(0).finishedEpisodes.size(); ++e) {
      const auto& a = normalized.batch(0).finishedEpisodes[e];
      const auto& b = plain.batch(0).finishedEpisodes[e];
      EXPECT_EQ(a.agent, b.agent);
      EXPECT_EQ(a.episodeReturn, b.episodeReturn);
      EXPECT_EQ(a.termSums, b.termSums);
      ++summaries;
    }
    EXPECT_EQ(normalized.batch(0).rawRewards, plain.batch(0).rewards);
  }
  EXPECT_GT(summaries, 5);
}

TEST(VecNormalize, TrainingOffFreezesStatistics) {
  VecNormalize env(std::make_unique<VecEnv>(countingEnvs({3, 4}, 2.0f)), {.observation = true, .reward = true});
  env.reset(1);
  for (int i = 0; i < 10; ++i) env.step();
  env.setTraining(false);
  EXPECT_FALSE(env.training());
  const NormalizerStatistics frozen = env.statistics(0);
  for (int i = 0; i < 10; ++i) env.step();
  env.reset(2);
  const NormalizerStatistics after = env.statistics(0);
  EXPECT_EQ(after.obsMean, frozen.obsMean);
  EXPECT_EQ(after.obsVar, frozen.obsVar);
  EXPECT_EQ(after.obsCount, frozen.obsCount);
  EXPECT_EQ(after.returnVar, frozen.returnVar);
  EXPECT_EQ(after.returnCount, frozen.returnCount);
  // Observations are still normalized, with the frozen numbers.
  const AgentBatch& inner = env.inner().batch(0);
  const double z = (inner.observations(1, 0) - frozen.obsMean[1]) / std::sqrt(frozen.obsVar[1] + 1e-8);
  EXPECT_FLOAT_EQ(env.batch(0).observations(1, 0), static_cast<float>(z));
}

TEST(VecNormalize, ClipsObservationsAndRewards) {
  VecNormalize env(std::make_unique<VecEnv>(countingEnvs({100})),
                   {.observation = true, .reward = true, .clipObs = 5.0, .clipReward = 2.0});
  NormalizerStatistics stats = env.statistics(0);
  stats.obsMean.setConstant(-100.0);
  stats.obsVar.setConstant(1e-6);
  stats.returnVar = 1e-6;
  env.setStatistics(0, stats);
  env.setTraining(false);
  env.reset(1);
  env.batch(0).actions(0, 0) = 1.0f;
  env.step();
  EXPECT_FLOAT_EQ(env.batch(0).observations(0, 0), 5.0f);
  EXPECT_FLOAT_EQ(env.batch(0).rewards[0], 2.0f);
  EXPECT_FLOAT_EQ(env.batch(0).rawRewards[0], 1.5f);
  EXPECT_EQ(env.behaviour(0).observationSpace.describe(), "Box(2,) [-5, 5]");
}

TEST(VecNormalize, RewardOnlyLeavesObservationsRaw) {
  VecNormalize env(std::make_unique<VecEnv>(countingEnvs({4})), {.observation = false, .reward = true});
  env.reset(3);
  env.step();
  EXPECT_EQ(env.batch(0).observations, env.inner().batch(0).observations);
  EXPECT_NE(env.batch(0).rewards[0], env.batch(0).rawRewards[0]);
}

// A batch env with a Discrete observation space, which cannot be normalized.
class DiscreteObservationEnv final : public AgentBatchEnv {
 public:
  DiscreteObservationEnv() {
    m_info.observationSpace = Space::discrete(3);
    m_info.actionSpace = Space::discrete(2);
  }
  int numBehaviours() const override { return 1; }
  const BehaviourInfo& behaviour(int) const override { return m_info; }
  AgentBatch& batch(int) override { return m_batch; }
  void reset(std::uint64_t) override {}
  void step() override {}
  void setRewardWeights(int, const Eigen::VectorXd&) override {}
  void setSceneParams(const ParamSet&) override {}
  void save(BinaryWriter&) const override {}
  void load(BinaryReader&) override {}
  RenderDescription renderDescription() const override { return {}; }
  void poses(PoseSnapshot&) const override {}

 private:
  BehaviourInfo m_info;
  AgentBatch m_batch;
};

TEST(VecNormalize, RefusesNonBoxObservationsAndBadOptions) {
  auto make = [](std::unique_ptr<AgentBatchEnv> inner, NormalizeOptions options) {
    return VecNormalize(std::move(inner), options);
  };
  NormalizeOptions rewardOnly{.observation = false, .reward = true};
  EXPECT_THROW(make(std::make_unique<DiscreteObservationEnv>(), {.observation = true}), InputError);
  EXPECT_NO_THROW(make(std::make_unique<DiscreteObservationEnv>(), rewardOnly));
  NormalizeOptions badGamma{.reward = true, .gamma = 1.5};
  EXPECT_THROW(make(std::make_unique<VecEnv>(countingEnvs({2})), badGamma), InputError);
  NormalizeOptions badClip{.reward = true, .clipReward = 0.0};
  EXPECT_THROW(make(std::make_unique<VecEnv>(countingEnvs({2})), badClip), InputError);
}

}  // namespace
}  // namespace dojo::core
