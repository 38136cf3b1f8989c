// The on-policy base: what act()/observe() store, truncation bootstrapping, episode starts,
// action clipping and the resulting advantages, with a stub policy whose values are known.
#include <gtest/gtest.h>

#include "core/rl/common/on_policy_algorithm.h"
#include "core/rl/common/rollout_buffer.h"

namespace dojo::rl {
namespace {

// Policy stub: action = observation, V(s) = 10 · s, log π = −s; train() records the buffer.
class StubLearner final : public OnPolicyAlgorithm {
 public:
  StubLearner(const BehaviourInfo& behaviour, const RolloutSettings& settings)
      : OnPolicyAlgorithm(behaviour, settings, 1), m_statUpdates(declareStat("train/updates")) {}

  void setParams(const ParamSet&) override {}
  const ParamSet& params() const override { return m_params; }

  Eigen::MatrixXf rewards, starts, values, actions, advantages, returns, logProbs;
  int trained = 0;

 protected:
  void policySample(const Eigen::MatrixXf& obs, core::Rng&, Eigen::MatrixXf& a, Eigen::VectorXf& v,
                    Eigen::VectorXf& logp) override {
    a = obs;
    v = 10.0f * obs.row(0).transpose();
    logp = -obs.row(0).transpose();
  }
  void policyMode(const Eigen::MatrixXf& obs, Eigen::MatrixXf& a) override { a = 2.0f * obs; }
  void policyValues(const Eigen::MatrixXf& obs, Eigen::VectorXf& v) override { v = 10.0f * obs.row(0).transpose(); }
  void train(const TrainingProgress&, std::vector<double>& stats) override {
    rewards = buffer().rewards();
    starts = buffer().episodeStarts();
    values = buffer().values();
    actions = buffer().actions();
    advantages = buffer().advantages();
    returns = buffer().returns();
    logProbs = buffer().logProbs();
    ++trained;
    stats[m_statUpdates] = static_cast<double>(trained);
  }
  void saveLearner(core::BinaryWriter& out) const override { out.write<int>(trained); }
  void loadLearner(core::BinaryReader& in) override { trained = in.read<int>(); }

 private:
  int m_statUpdates;
  ParamSet m_params;
};

BehaviourInfo oneDimensional(int agents) {
  BehaviourInfo info;
  info.observationSpace.kind = core::Space::Kind::Box;
  info.observationSpace.low = Eigen::VectorXf::Constant(1, -100.0f);
  info.observationSpace.high = Eigen::VectorXf::Constant(1, 100.0f);
  info.observationSpace.shape = {1};
  info.actionSpace = info.observationSpace;
  info.actionSpace.low(0) = -1.0f;
  info.actionSpace.high(0) = 1.0f;
  info.numAgents = agents;
  return info;
}

AgentBatch makeBatch(int agents) {
  AgentBatch batch;
  batch.observations.setZero(1, agents);
  batch.actions.setZero(1, agents);
  batch.rewards.setZero(agents);
  batch.terminated.assign(agents, 0);
  batch.truncated.assign(agents, 0);
  batch.finalObservations.setZero(1, agents);
  return batch;
}

// One step: act on `obs`, then the env reports reward 1, the given ends and the next observation.
void step(StubLearner& learner, AgentBatch& batch, float obs, float next, bool terminated, bool truncated,
          float final = 0.0f) {
  batch.observations(0, 0) = obs;
  learner.act(batch.observations, batch.actions);
  batch.rewards(0) = 1.0f;
  batch.terminated[0] = terminated;
  batch.truncated[0] = truncated;
  batch.finalObservations(0, 0) = final;
  batch.observations(0, 0) = next;
  learner.observe(batch, {0, 1});
}

TEST(OnPolicyRollout, BootstrapsTruncationAndTracksEpisodeStarts) {
  StubLearner learner(oneDimensional(1), {.nSteps = 3, .gamma = 0.5f, .gaeLambda = 1.0f});
  AgentBatch batch = makeBatch(1);
  step(learner, batch, 1.0f, 2.0f, false, false);
  EXPECT_FALSE(learner.wantsUpdate());
  step(learner, batch, 2.0f, 7.0f, false, true, 3.0f);  // time limit: r += γ·V(3) = 0.5 · 30
  step(learner, batch, 7.0f, 9.0f, true, false);        // terminal: no bootstrap
  ASSERT_TRUE(learner.wantsUpdate());
  learner.update({3, 3});

  EXPECT_FLOAT_EQ(learner.rewards(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(learner.rewards(0, 1), 16.0f);
  EXPECT_FLOAT_EQ(learner.rewards(0, 2), 1.0f);
  EXPECT_EQ(learner.starts, (Eigen::MatrixXf(1, 3) << 1, 0, 1).finished());
  EXPECT_EQ(learner.values, (Eigen::MatrixXf(1, 3) << 10, 20, 70).finished());
  EXPECT_EQ(learner.logProbs, (Eigen::MatrixXf(1, 3) << -1, -2, -7).finished());
  // The buffer keeps unclipped actions.
  EXPECT_EQ(learner.actions, (Eigen::MatrixXf(1, 3) << 1, 2, 7).finished());
  // λ = 1, γ = 0.5: A2 = 1 − 70; A1 = 16 − 20 (next is a new episode); A0 = 1 + 0.5·20 − 10 + 0.5·A1.
  EXPECT_FLOAT_EQ(learner.advantages(0, 2), -69.0f);
  EXPECT_FLOAT_EQ(learner.advantages(0, 1), -4.0f);
  EXPECT_FLOAT_EQ(learner.advantages(0, 0), -1.0f);
  EXPECT_EQ(learner.returns, (Eigen::MatrixXf(1, 3) << 9, 16, 1).finished());
  EXPECT_FALSE(learner.wantsUpdate());
}

TEST(OnPolicyRollout, TerminatedAndTruncatedTogetherIsNotBootstrapped) {
  StubLearner learner(oneDimensional(1), {.nSteps = 1, .gamma = 0.5f, .gaeLambda = 1.0f});
  AgentBatch batch = makeBatch(1);
  step(learner, batch, 1.0f, 5.0f, true, true, 3.0f);
  learner.update({1, 1});
  EXPECT_FLOAT_EQ(learner.rewards(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(learner.returns(0, 0), 1.0f);
}

TEST(OnPolicyRollout, LastValueBootstrapsAndDoneCarriesIntoNextRollout) {
  StubLearner learner(oneDimensional(1), {.nSteps = 1, .gamma = 0.5f, .gaeLambda = 0.9f});
  AgentBatch batch = makeBatch(1);
  step(learner, batch, 1.0f, 4.0f, false, false);
  learner.update({1, 2});
  EXPECT_FLOAT_EQ(learner.returns(0, 0), 1.0f + 0.5f * 40.0f);
  EXPECT_FLOAT_EQ(learner.starts(0, 0), 1.0f);
  step(learner, batch, 4.0f, 6.0f, true, false);
  learner.update({2, 2});
  EXPECT_FLOAT_EQ(learner.starts(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(learner.returns(0, 0), 1.0f);
  step(learner, batch, 6.0f, 0.0f, false, false);
  learner.update({3, 3});
  EXPECT_FLOAT_EQ(learner.starts(0, 0), 1.0f);
}

TEST(OnPolicyRollout, ClipsBoxActionsForTheEnvOnly) {
  StubLearner learner(oneDimensional(2), {.nSteps = 2});
  Eigen::MatrixXf obs(1, 2), actions;
  obs << -3.0f, 0.25f;
  learner.act(obs, actions);
  EXPECT_EQ(actions, (Eigen::MatrixXf(1, 2) << -1.0f, 0.25f).finished());
  learner.predict(obs, actions);  // mode = 2·obs, clipped
  EXPECT_EQ(actions, (Eigen::MatrixXf(1, 2) << -1.0f, 0.5f).finished());
}

TEST(OnPolicyRollout, ProtocolErrorsAreReported) {
  StubLearner learner(oneDimensional(1), {.nSteps = 1});
  AgentBatch batch = makeBatch(1);
  EXPECT_THROW(learner.observe(batch, {0, 1}), std::logic_error);
  EXPECT_THROW(learner.update({0, 1}), std::logic_error);
  Eigen::MatrixXf wrong(2, 1), actions;
  EXPECT_THROW(learner.act(wrong, actions), std::invalid_argument);
  step(learner, batch, 1.0f, 2.0f, false, false);
  EXPECT_THROW(learner.act(batch.observations, batch.actions), std::logic_error);
}

TEST(OnPolicyRollout, SaveLoadResumesMidRollout) {
  const RolloutSettings settings{.nSteps = 3, .gamma = 0.5f, .gaeLambda = 1.0f};
  StubLearner original(oneDimensional(1), settings);
  AgentBatch batch = makeBatch(1);
  step(original, batch, 1.0f, 2.0f, false, false);
  batch.observations(0, 0) = 2.0f;
  original.act(batch.observations, batch.actions);  // pending step is part of the state
  core::BinaryWriter out;
  original.save(out);

  StubLearner copy(oneDimensional(1), settings);
  core::BinaryReader in(out.bytes(), "state");
  copy.load(in);
  EXPECT_TRUE(in.atEnd());
  for (StubLearner* learner : {&original, &copy}) {
    batch.rewards(0) = 1.0f;
    batch.terminated[0] = 0;
    batch.truncated[0] = 1;
    batch.finalObservations(0, 0) = 3.0f;
    batch.observations(0, 0) = 7.0f;
    learner->observe(batch, {2, 3});
    batch.truncated[0] = 0;
    step(*learner, batch, 7.0f, 9.0f, true, false);
    learner->update({3, 3});
  }
  EXPECT_EQ(original.rewards, copy.rewards);
  EXPECT_EQ(original.returns, copy.returns);
  EXPECT_EQ(original.starts, copy.starts);

  // Truncated or mismatched states are refused with InputError.
  core::BinaryReader truncated(out.bytes().substr(0, out.bytes().size() / 2), "state");
  EXPECT_THROW(copy.load(truncated), core::InputError);
  StubLearner twoAgents(oneDimensional(2), settings);
  core::BinaryReader other(out.bytes(), "state");
  EXPECT_THROW(twoAgents.load(other), core::InputError);
}

TEST(RolloutBuffer, CommitsUntilFull) {
  RolloutBuffer buffer(2, 3, 4, 1);
  EXPECT_EQ(buffer.size(), 6);
  buffer.stepObservations().setConstant(1.0f);
  buffer.commit();
  buffer.stepObservations().setConstant(2.0f);
  buffer.commit();
  EXPECT_TRUE(buffer.full());
  EXPECT_THROW(buffer.commit(), std::logic_error);
  // Sample k = t · agents + i.
  EXPECT_EQ(buffer.observations()(0, 2), 1.0f);
  EXPECT_EQ(buffer.observations()(0, 3), 2.0f);
  buffer.reset();
  EXPECT_EQ(buffer.position(), 0);
}

}  // namespace
}  // namespace dojo::rl
