// Soft Actor-Critic: Haarnoja, Zhou, Abbeel & Levine, "Soft Actor-Critic: Off-Policy Maximum
// Entropy Deep Reinforcement Learning with a Stochastic Actor", ICML 2018, and Haarnoja et al.,
// "Soft Actor-Critic Algorithms and Applications", 2018 (automatic entropy tuning), following
// Stable-Baselines3's SAC.
//  1. The actor maps s to [μ; log σ] (one MLP, two linear heads stacked); actions are
//     a = tanh(μ + σ·ε) in [−1, 1], rescaled to the Box bounds for the env and stored unscaled.
//  2. Twin critics Q₁, Q₂ on [s; a] with target copies updated by Polyak averaging with τ every
//     target_update_interval gradient steps (counted over the whole run).
//  3. Critic target y = r + γ(1 − terminated)·(min_k Q̄_k(s′, a′) − α·log π(a′|s′)), a′ ~ π(·|s′);
//     critic loss ½ Σ_k mean (Q_k(s, a) − y)².
//  4. Actor loss mean(α·log π(ã|s) − min_k Q_k(s, ã)), ã ~ π(·|s) reparameterized, evaluated
//     with the critics just updated; its gradient is written out by hand (SacActorObjective).
//  5. With ent_coef_auto, log α follows the loss −log α·mean(log π(ã|s) + H̄), H̄ = −dim(A) by
//     default; α = exp(log α) is read before its own step and used throughout the gradient step.
//  6. Adam for every parameter group, all at learning_rate; no gradient clipping (as SB3).
//  7. A live ent_coef edit sets α itself (log α ← log ent_coef) when α is learned, as it does when
//     α is fixed.
//  8. Acting uses a copy of the actor refreshed after each update phase, so acting and training
//     keep their own batch-sized buffers and nothing is reallocated per step.
//  9. With a CNN extractor (SB2's CNN policies, as the gripper seed used them) the actor is its own trunk
//     followed by its MLP, and the critics Q₁, Q₂ are MLP heads on [trunk(s); a] over one shared trunk:
//     the trunk's gradient is the sum of both critic losses' feature gradients and it has its own Adam.
//     The target critics have their own copy of the trunk, Polyak-averaged with the heads. The actor
//     loss reuses the trunk features of s from the critic pass of the same step (as SB2 evaluates every
//     loss on one forward pass), so each step runs the CNN forward four times and backward twice.
#include "core/rl/sac/sac_algorithm.h"

#include <cmath>

#include "core/base/input_error.h"
#include "core/nn/loss.h"
#include "core/rl/common/learner_state.h"

namespace dojo::rl {
namespace {

nn::MlpSpec mlpSpec(const SacConfig& config, int inputs, int outputs) {
  nn::MlpSpec spec;
  spec.inputSize = inputs;
  spec.hidden = config.netArch;
  spec.outputSize = outputs;
  spec.activation = config.activationFn;
  spec.init = nn::Init::TorchDefault;
  return spec;
}

// The actor: its own CNN trunk (when the extractor has one), then the MLP to [μ; log σ].
nn::Network makeActor(const SacConfig& config, const core::Space& observation, int actions, core::Rng& rng) {
  nn::Network trunk = makeTrunk(config.features, observation, rng);
  nn::Network head(mlpSpec(config, featureSize(trunk, observation), 2 * actions), rng);
  if (trunk.layers().empty()) return head;
  trunk.append(head);
  return trunk;
}

nn::OptimizerOptions adam(double learningRate) {
  nn::OptimizerOptions options;
  options.kind = nn::OptimizerOptions::Kind::Adam;
  options.learningRate = learningRate;
  return options;
}

}  // namespace

SacAlgorithm::SacAlgorithm(const SacConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed)
    : OffPolicyAlgorithm(behaviour, config.loopSettings(), seed,
                         std::make_unique<ReplayBuffer>(config.bufferSize, behaviour.observationSpace.flatSize(),
                                                        behaviour.actionSpace.flatSize(),
                                                        observationStorageFor(behaviour.observationSpace))),
      m_config(config),
      m_params(core::paramSetOf(config)),
      m_targetEntropy(config.targetEntropy != 0.0 ? static_cast<float>(config.targetEntropy)
                                                  : -static_cast<float>(behaviour.actionSpace.flatSize())),
      m_workers(makeWorkers(config.features)),
      m_actor(makeActor(config, behaviour.observationSpace, actionSize(), rng())),
      m_criticTrunk(makeTrunk(config.features, behaviour.observationSpace, rng())),
      m_q1(mlpSpec(config, featureSize(m_criticTrunk, behaviour.observationSpace) + actionSize(), 1), rng()),
      m_q2(mlpSpec(config, featureSize(m_criticTrunk, behaviour.observationSpace) + actionSize(), 1), rng()),
      m_actorOptimizer(adam(config.learningRate), static_cast<int>(m_actor.parameters().size())),
      m_q1Optimizer(adam(config.learningRate), static_cast<int>(m_q1.parameters().size())),
      m_q2Optimizer(adam(config.learningRate), static_cast<int>(m_q2.parameters().size())),
      m_criticTrunkOptimizer(adam(config.learningRate), static_cast<int>(m_criticTrunk.parameters().size())),
      m_entCoefOptimizer(adam(config.learningRate), 1) {
  // Every network splits its batch over the learner's pool; targets start as copies of the critics;
  // α starts at ent_coef.
  for (nn::Network* network : {&m_actor, &m_criticTrunk, &m_q1, &m_q2}) network->setWorkers(m_workers);
  m_actingActor = m_actor;
  m_criticTrunkTarget = m_criticTrunk;
  m_q1Target = m_q1;
  m_q2Target = m_q2;
  m_logEntCoef.setConstant(1, static_cast<float>(std::log(config.entCoef)));
  m_logEntCoefGradient.setZero(1);
  // SB3's names; averaged over log_interval phases, the update count kept.
  m_statActorLoss = declareStat("train/actor_loss");
  m_statCriticLoss = declareStat("train/critic_loss");
  m_statEntCoef = declareStat("train/ent_coef");
  m_statEntCoefLoss = declareStat("train/ent_coef_loss");
  m_statLearningRate = declareStat("train/learning_rate");
  m_statUpdates = declareStat("train/n_updates", StatReduction::Last);
}

float SacAlgorithm::entropyCoefficient() const {
  return m_config.entCoefAuto ? std::exp(m_logEntCoef[0]) : static_cast<float>(m_config.entCoef);
}

void SacAlgorithm::fillNoise(Eigen::MatrixXf& noise) {
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise.data()[i] = static_cast<float>(rng().normal());
}

void SacAlgorithm::assembleCriticInput(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                                       Eigen::MatrixXf& input) {
  input.resize(observations.rows() + actions.rows(), observations.cols());
  input.topRows(observations.rows()) = observations;
  input.bottomRows(actions.rows()) = actions;
}

void SacAlgorithm::explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) {
  // One reparameterized sample per agent from the acting copy of the actor.
  const Eigen::MatrixXf& output = m_actingActor.forward(observations);
  m_actNoise.resize(actionSize(), observations.cols());
  fillNoise(m_actNoise);
  m_actPolicy.sample(output, m_actNoise);
  bufferActions = m_actPolicy.actions();
}

void SacAlgorithm::predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  SquashedGaussian::mode(m_actingActor.forward(observations), m_predictActions);
  toEnvActions(m_predictActions, actions);
}

void SacAlgorithm::train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) {
  const int batch = loopSettings().batchSize;
  const auto gamma = static_cast<float>(m_config.gamma);
  for (nn::Optimizer* optimizer :
       {&m_actorOptimizer, &m_q1Optimizer, &m_q2Optimizer, &m_criticTrunkOptimizer, &m_entCoefOptimizer})
    optimizer->setLearningRate(m_config.learningRate);
  m_noise.resize(actionSize(), batch);
  m_nextNoise.resize(actionSize(), batch);
  m_targets.resize(1, batch);

  double actorLossSum = 0.0, criticLossSum = 0.0, entCoefSum = 0.0, entCoefLossSum = 0.0;
  for (int step = 0; step < gradientSteps; ++step) {
    buffer().sample(batch, rng(), m_batch);

    // Soft Bellman target from the target critics at a fresh a′ ~ π(·|s′).
    const float alpha = entropyCoefficient();
    fillNoise(m_nextNoise);
    m_nextPolicy.sample(m_actor.forward(m_batch.nextObservations), m_nextNoise);
    const Eigen::MatrixXf& nextFeatures =
        hasTrunk() ? m_criticTrunkTarget.forward(m_batch.nextObservations) : m_batch.nextObservations;
    assembleCriticInput(nextFeatures, m_nextPolicy.actions(), m_nextCriticInput);
    const Eigen::MatrixXf& nextQ1 = m_q1Target.forward(m_nextCriticInput);
    const Eigen::MatrixXf& nextQ2 = m_q2Target.forward(m_nextCriticInput);
    for (int i = 0; i < batch; ++i) {
      const float softValue = std::min(nextQ1(0, i), nextQ2(0, i)) - alpha * m_nextPolicy.logProb()[i];
      m_targets(0, i) = m_batch.rewards[i] + (1.0f - m_batch.terminated[i]) * gamma * softValue;
    }

    // Reparameterized sample at s; the actor's forward cache now belongs to this pass.
    fillNoise(m_noise);
    m_policy.sample(m_actor.forward(m_batch.observations), m_noise);

    // Entropy coefficient: ∂/∂log α of −log α·mean(log π + H̄) is −mean(log π + H̄).
    double entCoefLoss = 0.0;
    if (m_config.entCoefAuto) {
      const double meanGap = static_cast<double>(m_policy.logProb().mean()) + m_targetEntropy;
      entCoefLoss = -static_cast<double>(m_logEntCoef[0]) * meanGap;
      m_logEntCoefGradient[0] = static_cast<float>(-meanGap);
      m_entCoefOptimizer.step(m_logEntCoef, m_logEntCoefGradient);
    }

    // Critics: ½·MSE each toward y on the replayed (s, a); the shared trunk collects both feature gradients.
    const Eigen::MatrixXf& features =
        hasTrunk() ? m_criticTrunk.forward(m_batch.observations, true) : m_batch.observations;
    assembleCriticInput(features, m_batch.actions, m_criticInput);
    if (hasTrunk()) m_gradFeatures.setZero(features.rows(), batch);
    double criticLoss = 0.0;
    for (auto [critic, optimizer] : {std::pair{&m_q1, &m_q1Optimizer}, std::pair{&m_q2, &m_q2Optimizer}}) {
      const Eigen::MatrixXf& q = critic->forward(m_criticInput, true);
      criticLoss += 0.5 * nn::mseLoss(q, m_targets, m_gradQ);
      m_gradQ *= 0.5f;
      critic->zeroGradients();
      const Eigen::MatrixXf& gradInput = critic->backward(m_gradQ);
      if (hasTrunk()) m_gradFeatures += gradInput.topRows(features.rows());
      optimizer->step(critic->parameters(), critic->gradients());
    }
    if (hasTrunk()) {
      m_criticTrunk.zeroGradients();
      m_criticTrunk.backward(m_gradFeatures);
      m_criticTrunkOptimizer.step(m_criticTrunk.parameters(), m_criticTrunk.gradients());
    }

    // Actor: gradient of mean(α·log π − min Q) through the updated critic heads (on this step's features).
    const float actorLoss = m_actorObjective.evaluate(features, m_policy, alpha, m_q1, m_q2, m_gradActorOutput);
    m_actor.zeroGradients();
    m_actor.backward(m_gradActorOutput);
    m_actorOptimizer.step(m_actor.parameters(), m_actor.gradients());

    // Target critics trail the critics.
    addUpdates(1);
    if (numUpdates() % m_config.targetUpdateInterval == 0) {
      if (hasTrunk()) m_criticTrunkTarget.polyakUpdate(m_criticTrunk, static_cast<float>(m_config.tau));
      m_q1Target.polyakUpdate(m_q1, static_cast<float>(m_config.tau));
      m_q2Target.polyakUpdate(m_q2, static_cast<float>(m_config.tau));
    }

    actorLossSum += actorLoss;
    criticLossSum += criticLoss;
    entCoefSum += alpha;
    entCoefLossSum += entCoefLoss;
  }
  if (gradientSteps > 0) m_actingActor.copyFrom(m_actor);

  // Phase means, as SB3 logs them.
  const double n = std::max(1, gradientSteps);
  phase[m_statActorLoss] = actorLossSum / n;
  phase[m_statCriticLoss] = criticLossSum / n;
  phase[m_statEntCoef] = gradientSteps > 0 ? entCoefSum / n : entropyCoefficient();
  phase[m_statEntCoefLoss] = entCoefLossSum / n;
  phase[m_statLearningRate] = m_config.learningRate;
  phase[m_statUpdates] = static_cast<double>(numUpdates());
}

void SacAlgorithm::setParams(const ParamSet& params) {
  // The Live keys change, the loop's among them; a new ent_coef while α is learned restarts α there.
  const core::LiveEdits edits = core::applyLiveEdits(m_config, params);
  if (edits.changed(m_config.entCoef) && m_config.entCoefAuto)
    m_logEntCoef.setConstant(1, static_cast<float>(std::log(m_config.entCoef)));
  applyLoopEdits(params);
  m_params = core::paramSetOf(m_config);
}

UpdateStats SacAlgorithm::scheduleValues() const {
  return {{"train/ent_coef", entropyCoefficient()}, {"train/learning_rate", m_config.learningRate}};
}

void SacAlgorithm::saveModel(core::BinaryWriter& out) const {
  // Version 2 appends the critic trunk, its target and its optimizer; MLP learners keep version 1.
  writeStateHeader(out, "sac", hasTrunk() ? 2 : 1);
  m_actor.save(out);
  m_q1.save(out);
  m_q2.save(out);
  m_q1Target.save(out);
  m_q2Target.save(out);
  m_actorOptimizer.save(out);
  m_q1Optimizer.save(out);
  m_q2Optimizer.save(out);
  m_entCoefOptimizer.save(out);
  out.writeMatrix(m_logEntCoef);
  if (hasTrunk()) {
    m_criticTrunk.save(out);
    m_criticTrunkTarget.save(out);
    m_criticTrunkOptimizer.save(out);
  }
}

void SacAlgorithm::loadModel(core::BinaryReader& in) {
  const std::uint32_t version = readStateHeader(in, "sac", {0, 1, 2});  // 0: the bare tag of version 1's layout
  if ((version == 2) != hasTrunk())
    throw core::InputError({in.source()}, std::string("the SAC state was saved ") +
                                              (version == 2 ? "with" : "without") +
                                              " a CNN critic trunk, this learner has the other extractor");
  m_actor.load(in);
  m_q1.load(in);
  m_q2.load(in);
  m_q1Target.load(in);
  m_q2Target.load(in);
  m_actorOptimizer.load(in);
  m_q1Optimizer.load(in);
  m_q2Optimizer.load(in);
  m_entCoefOptimizer.load(in);
  const auto logEntCoef = in.readMatrix<nn::Vector>(1, 1);
  if (!std::isfinite(logEntCoef[0])) in.corrupt("SAC log entropy coefficient");
  if (hasTrunk()) {
    m_criticTrunk.load(in);
    m_criticTrunkTarget.load(in);
    m_criticTrunkOptimizer.load(in);
  }
  m_logEntCoef = logEntCoef;
  m_actingActor.copyFrom(m_actor);
}

PolicyExport SacAlgorithm::exportPolicy() const {
  // predict() is tanh of the mean (the first half of the actor's outputs), rescaled to the bounds.
  return {"tanh_rescale", &m_actingActor};
}

void registerSac(AlgorithmRegistry& registry) {
  registry.add({
      .id = "sac",
      .displayName = "SAC",
      .description = "Soft Actor-Critic: off-policy maximum-entropy actor-critic with twin critics and a learned "
                     "entropy coefficient, for continuous actions (Haarnoja et al. 2018).",
      .paramSpecs = [] { return core::paramSpecsOf<SacConfig>(); },
      .supports =
          [](const core::Space& observation, const core::Space& action) {
            return observation.kind == core::Space::Kind::Box && action.kind == core::Space::Kind::Box &&
                   action.low.size() > 0 && action.low.allFinite() && action.high.allFinite() &&
                   (action.low.array() < action.high.array()).all();
          },
      .create = [](const ParamSet& params, const BehaviourInfo& behaviour,
                   std::uint64_t seed) -> std::unique_ptr<Algorithm> {
        return std::make_unique<SacAlgorithm>(core::configFrom<SacConfig>(params), behaviour, seed);
      },
  });
}

}  // namespace dojo::rl
