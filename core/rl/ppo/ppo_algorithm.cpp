// Proximal Policy Optimization.
// Schulman, Wolski, Dhariwal, Radford, Klimov (2017), "Proximal Policy Optimization Algorithms",
// arXiv:1707.06347; implementation details as in Stable-Baselines3's PPO and Huang et al. (2022),
// "The 37 Implementation Details of Proximal Policy Optimization" (ICLR blog track):
//  1. Separate actor and critic MLPs (net_arch pi / vf), tanh by default (relu, or ML-Agents' swish);
//     orthogonal weights with gain √2 in hidden layers, 0.01 on the policy head and 1 on the value
//     head; zero biases (mlagents_init: ML-Agents' Kaiming-normal scheme, see actor_critic_policy.cpp).
//  2. Discrete actions: a categorical over logits. Box actions: a diagonal Gaussian whose log σ is
//     a free parameter (not a network output) starting at log_std_init; the env receives the
//     sample clipped to the Box bounds while the buffer keeps the unclipped sample.
//  3. Rollouts of n_steps per agent from every agent in lockstep, one batched forward per step.
//  4. Time-limit truncation bootstraps: r ← r + γ·V(s_final) (the on-policy base).
//  5. GAE(λ) advantages; the value targets are the λ-returns A + V.
//  6. Learning rate, clip range and entropy coefficient follow their schedules (constant, or linear
//     in progress_remaining down to a floor: 0 as SB3, or ML-Agents' 1e-10, 0.1 and 1e-5), evaluated
//     once at the start of each update.
//  7. n_epochs passes over the rollout, each in a fresh random order from the learner's Rng,
//     cut into minibatches of batch_size.
//  8. Advantages are normalized per minibatch (mean 0, unbiased std 1, + 1e-8).
//  9. Clipped surrogate objective; the approximate KL is mean((r − 1) − log r) and the clip
//     fraction the share of |r − 1| > ε.
// 10. Value loss: mean squared error to the returns, optionally on a prediction clipped to
//     V_old ± clip_range_vf (SB3's form: no max with the unclipped loss).
// 11. Entropy bonus ent_coef · H (entropy loss −mean H).
// 12. With target_kl, the update stops before the step of the first minibatch whose approximate
//     KL exceeds 1.5 · target_kl.
// 13. The gradient of all parameters together is clipped to the global norm max_grad_norm.
// 14. Adam with ε = 1e-5; one optimizer per parameter group, which equals one Adam over all
//     parameters because Adam acts element-wise and every group steps together.
// 15. Gradients are derived by hand (see ppo_loss.cpp and distributions.cpp) and pushed through
//     the networks' backward passes.
// 16. Logged per update: SB3's train/ keys, including the explained variance of the rollout's
//     values for its returns.
#include "core/rl/ppo/ppo_algorithm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/rl/common/learner_state.h"
#include "core/rl/common/schedules.h"

namespace dojo::rl {

namespace {

// 1: a bare version number first; 2: the "ppo/2" header.
constexpr std::uint32_t kPpoStateVersion = 2;

RolloutSettings rolloutSettingsOf(const PpoConfig& config) {
  return {config.nSteps, static_cast<float>(config.gamma), static_cast<float>(config.gaeLambda)};
}

ActorCriticSpec policySpecOf(const PpoConfig& config) {
  return {config.netArchPi,
          config.netArchVf,
          config.activationFn,
          config.orthoInit,
          static_cast<float>(config.logStdInit),
          config.mlagentsInit};
}

nn::OptimizerOptions adamOf(const PpoConfig& config) {
  nn::OptimizerOptions options;
  options.kind = nn::OptimizerOptions::Kind::Adam;
  options.learningRate = config.learningRate;
  options.epsilon = 1e-5;
  return options;
}

// 1 − Var(y − ŷ) / Var(y) over all entries; NaN when the targets are constant.
double explainedVariance(const Eigen::MatrixXf& predictions, const Eigen::MatrixXf& targets) {
  // Two passes in double: means, then the centred second moments.
  const Eigen::Index n = targets.size();
  double meanY = 0.0, meanResidual = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    meanY += targets.data()[k];
    meanResidual += static_cast<double>(targets.data()[k]) - predictions.data()[k];
  }
  meanY /= static_cast<double>(n);
  meanResidual /= static_cast<double>(n);
  double varY = 0.0, varResidual = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double y = targets.data()[k];
    const double residual = y - predictions.data()[k];
    varY += (y - meanY) * (y - meanY);
    varResidual += (residual - meanResidual) * (residual - meanResidual);
  }
  if (varY == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - varResidual / varY;
}

// Mean σ of a Gaussian policy (SB3's train/std).
double meanStd(const Eigen::VectorXf& logStd) {
  double sum = 0.0;
  for (float value : logStd) sum += std::exp(static_cast<double>(value));
  return logStd.size() > 0 ? sum / static_cast<double>(logStd.size()) : 0.0;
}

}  // namespace

PpoAlgorithm::PpoAlgorithm(const PpoConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OnPolicyAlgorithm(behaviour, rolloutSettingsOf(config), seed),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_policy(policySpecOf(config), behaviour.observationSpace, behaviour.actionSpace, rng()),
      m_actorOptimizer(adamOf(config), static_cast<int>(m_policy.actor().parameters().size())),
      m_criticOptimizer(adamOf(config), static_cast<int>(m_policy.critic().parameters().size())),
      m_logStdOptimizer(adamOf(config), static_cast<int>(m_policy.logStd().size())) {
  // Minibatch storage, sized once: full minibatches and the remainder, if any.
  const int samples = buffer().size();
  const int batchSize = std::min(config.batchSize, samples);
  m_minibatch.resize(observationSize(), actionSize(), batchSize);
  if (samples % batchSize != 0) m_remainderMinibatch.resize(observationSize(), actionSize(), samples % batchSize);
  m_indices.resize(samples);

  // SB3's statistics, in its order.
  m_statPolicyLoss = declareStat("train/policy_gradient_loss");
  m_statValueLoss = declareStat("train/value_loss");
  m_statEntropyLoss = declareStat("train/entropy_loss");
  m_statApproxKl = declareStat("train/approx_kl");
  m_statClipFraction = declareStat("train/clip_fraction");
  m_statLoss = declareStat("train/loss");
  m_statExplainedVariance = declareStat("train/explained_variance");
  m_statLearningRate = declareStat("train/learning_rate");
  m_statClipRange = declareStat("train/clip_range");
  if (config.clipRangeVf > 0.0) m_statClipRangeVf = declareStat("train/clip_range_vf");
  // Only a scheduled entropy coefficient gets a column, so existing runs keep their train.csv header.
  if (config.entCoefSchedule != ScheduleKind::Constant) m_statEntCoef = declareStat("train/ent_coef");
  m_statUpdates = declareStat("train/n_updates");
  if (m_policy.hasLogStd()) m_statStd = declareStat("train/std");
}

void PpoAlgorithm::setParams(const ParamSet& params) {
  // Only the keys PpoConfig marks Live change; the rollout keeps its own copy of λ.
  core::applyLiveEdits(m_config, params);
  rolloutSettings().gaeLambda = static_cast<float>(m_config.gaeLambda);
  m_params = core::paramSetOf(m_config);
}

double PpoAlgorithm::learningRateAt(double remaining) const {
  return scheduleValue(m_config.lrSchedule, m_config.learningRate, remaining, m_config.lrFloor);
}

double PpoAlgorithm::clipRangeAt(double remaining) const {
  return scheduleValue(m_config.clipRangeSchedule, m_config.clipRange, remaining, m_config.clipRangeFloor);
}

double PpoAlgorithm::entCoefAt(double remaining) const {
  return scheduleValue(m_config.entCoefSchedule, m_config.entCoef, remaining, m_config.entCoefFloor);
}

UpdateStats PpoAlgorithm::scheduleValues() const {
  UpdateStats values = {{"train/learning_rate", learningRateAt(m_lastProgressRemaining)},
                        {"train/clip_range", clipRangeAt(m_lastProgressRemaining)},
                        {"train/ent_coef", entCoefAt(m_lastProgressRemaining)}};
  if (m_policy.hasLogStd()) values.emplace_back("train/std", meanStd(m_policy.logStd()));
  return values;
}

void PpoAlgorithm::policySample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions,
                                Eigen::VectorXf& values, Eigen::VectorXf& logProbs) {
  m_policy.sample(observations, rng, actions, values, logProbs);
}

void PpoAlgorithm::policyMode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_policy.mode(observations, actions);
}

std::vector<ParameterBlock> PpoAlgorithm::parameterBlocks() const {
  std::vector<ParameterBlock> blocks{networkBlock("actor", m_policy.actor()),
                                     networkBlock("critic", m_policy.critic())};
  if (m_policy.hasLogStd())
    blocks.push_back({"log_std", m_policy.logStd().data(), static_cast<std::size_t>(m_policy.logStd().size())});
  return blocks;
}

PolicyExport PpoAlgorithm::exportPolicy() const {
  // The actor's outputs are logits (argmax per branch) or the Gaussian mean (clipped to the bounds).
  const auto kind = behaviour().actionSpace.kind;
  const char* rule = kind == core::Space::Kind::Discrete        ? "argmax"
                     : kind == core::Space::Kind::MultiDiscrete ? "multi_argmax"
                                                                : "clip";
  return {rule, &m_policy.actor()};
}

void PpoAlgorithm::policyValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  m_policy.predictValues(observations, values);
}

void PpoAlgorithm::gatherMinibatch(int start, PpoMinibatch& batch) const {
  const RolloutBuffer& rollout = buffer();
  for (int j = 0; j < batch.size(); ++j) {
    const int k = m_indices[start + j];
    batch.observations.col(j) = rollout.observations().col(k);
    batch.actions.col(j) = rollout.actions().col(k);
    batch.oldValues(j) = rollout.values().data()[k];
    batch.oldLogProbs(j) = rollout.logProbs().data()[k];
    batch.advantages(j) = rollout.advantages().data()[k];
    batch.returns(j) = rollout.returns().data()[k];
  }
}

void PpoAlgorithm::train(const TrainingProgress& progress, std::vector<double>& stats) {
  // Schedules are evaluated once per update, at the current progress.
  const double remaining = progress.remaining();
  m_lastProgressRemaining = remaining;
  const double learningRate = learningRateAt(remaining);
  m_actorOptimizer.setLearningRate(learningRate);
  m_criticOptimizer.setLearningRate(learningRate);
  m_logStdOptimizer.setLearningRate(learningRate);
  PpoLossSettings settings;
  settings.clipRange = static_cast<float>(clipRangeAt(remaining));
  settings.clipRangeVf = static_cast<float>(m_config.clipRangeVf);
  settings.entCoef = static_cast<float>(entCoefAt(remaining));
  settings.vfCoef = static_cast<float>(m_config.vfCoef);
  settings.normalizeAdvantage = m_config.normalizeAdvantage;

  const int samples = buffer().size();
  const int batchSize = m_minibatch.size();
  double policySum = 0.0, valueSum = 0.0, entropySum = 0.0, klSum = 0.0, clipSum = 0.0;
  int minibatches = 0;
  PpoLossTerms last;
  bool continueTraining = true;
  for (int epoch = 0; epoch < m_config.nEpochs && continueTraining; ++epoch) {
    // A fresh random permutation per epoch (Fisher–Yates from the identity, as np.random.permutation).
    std::iota(m_indices.begin(), m_indices.end(), 0);
    for (int k = samples - 1; k > 0; --k)
      std::swap(m_indices[k], m_indices[static_cast<int>(rng().integer(static_cast<std::uint64_t>(k) + 1))]);

    for (int start = 0; start < samples; start += batchSize) {
      PpoMinibatch& batch = samples - start >= batchSize ? m_minibatch : m_remainderMinibatch;
      gatherMinibatch(start, batch);

      // Loss and gradient of the minibatch.
      m_policy.zeroGradients();
      last = m_loss.compute(m_policy, batch, settings, true);
      policySum += last.policyLoss;
      valueSum += last.valueLoss;
      entropySum += last.entropyLoss;
      klSum += last.approxKl;
      clipSum += last.clipFraction;
      ++minibatches;

      // Early stop on a policy that moved too far, before applying this step.
      if (m_config.targetKl > 0.0 && last.approxKl > 1.5 * m_config.targetKl) {
        continueTraining = false;
        break;
      }

      // Global gradient-norm clipping (as torch's clip_grad_norm_), then Adam.
      if (m_config.maxGradNorm > 0.0) {
        const double norm = m_policy.gradientNorm();
        const double scale = m_config.maxGradNorm / (norm + 1e-6);
        if (scale < 1.0) m_policy.scaleGradients(static_cast<float>(scale));
      }
      m_actorOptimizer.step(m_policy.actor().parameters(), m_policy.actor().gradients());
      m_criticOptimizer.step(m_policy.critic().parameters(), m_policy.critic().gradients());
      if (m_policy.hasLogStd()) m_logStdOptimizer.step(m_policy.logStd(), m_policy.logStdGradient());
    }
    ++m_nUpdates;
  }

  // Statistics with SB3's names: means over minibatches, the last total loss.
  const double count = std::max(1, minibatches);
  stats[m_statPolicyLoss] = policySum / count;
  stats[m_statValueLoss] = valueSum / count;
  stats[m_statEntropyLoss] = entropySum / count;
  stats[m_statApproxKl] = klSum / count;
  stats[m_statClipFraction] = clipSum / count;
  stats[m_statLoss] = last.loss;
  stats[m_statExplainedVariance] = explainedVariance(buffer().values(), buffer().returns());
  stats[m_statLearningRate] = learningRate;
  stats[m_statClipRange] = settings.clipRange;
  if (m_statClipRangeVf >= 0) stats[m_statClipRangeVf] = m_config.clipRangeVf;
  if (m_statEntCoef >= 0) stats[m_statEntCoef] = settings.entCoef;
  stats[m_statUpdates] = static_cast<double>(m_nUpdates);
  if (m_statStd >= 0) stats[m_statStd] = meanStd(m_policy.logStd());
}

void PpoAlgorithm::saveLearner(core::BinaryWriter& out) const {
  writeStateHeader(out, "ppo", kPpoStateVersion);
  m_policy.save(out);
  m_actorOptimizer.save(out);
  m_criticOptimizer.save(out);
  m_logStdOptimizer.save(out);
  out.write<std::int64_t>(m_nUpdates);
  out.write<double>(m_lastProgressRemaining);
}

void PpoAlgorithm::loadLearner(core::BinaryReader& in) {
  // Version 1 (same layout) opened with the number 1 (a header's first word is its tag length).
  if (in.peek<std::uint32_t>() == 1)
    in.read<std::uint32_t>();
  else
    readStateHeader(in, "ppo", {kPpoStateVersion});
  m_policy.load(in);
  m_actorOptimizer.load(in);
  m_criticOptimizer.load(in);
  m_logStdOptimizer.load(in);
  const auto nUpdates = in.read<std::int64_t>();
  const auto lastProgressRemaining = in.read<double>();
  if (nUpdates < 0) in.corrupt("negative PPO update count");
  m_nUpdates = nUpdates;
  m_lastProgressRemaining = lastProgressRemaining;
}

void registerPpo(AlgorithmRegistry& registry) {
  registry.add(AlgorithmEntry{
      .id = "ppo",
      .displayName = "PPO",
      .description = "Proximal Policy Optimization: on-policy actor-critic with a clipped surrogate objective and "
                     "GAE (Schulman et al. 2017, arXiv:1707.06347), with Stable-Baselines3's defaults.",
      .paramSpecs = [] { return core::paramSpecsOf<PpoConfig>(); },
      .supports = [](const core::Space& observation,
                     const core::Space& action) { return observation.kind == core::Space::Kind::Box; },
      .create = [](const ParamSet& params, const BehaviourInfo& behaviour,
                   std::uint64_t seed) -> std::unique_ptr<Algorithm> {
        return std::make_unique<PpoAlgorithm>(core::configFrom<PpoConfig>(params), behaviour, seed);
      }});
}

}  // namespace dojo::rl
