#pragma once
// Soft Actor-Critic for Box action spaces.

#include <cstdint>
#include <vector>

#include "core/nn/network.h"
#include "core/nn/optimizer.h"
#include "core/params/param_binding.h"
#include "core/rl/common/feature_extractor.h"
#include "core/rl/common/off_policy_algorithm.h"
#include "core/rl/common/squashed_gaussian.h"
#include "core/rl/sac/sac_actor_objective.h"

namespace dojo::rl {

/// SAC hyperparameters, with Stable-Baselines3's key names and defaults.
struct SacConfig : OffPolicySettings {
  /// Adam step size of actor, critics and entropy coefficient (learning_rate, > 0).
  double learningRate = 3e-4;
  /// Polyak coefficient of the target critics, target ← (1 − τ)·target + τ·critic (tau, in (0, 1]).
  double tau = 0.005;
  /// Discount factor (gamma, in [0, 1]).
  double gamma = 0.99;
  /// Learn the entropy coefficient α by dual gradient descent toward the target entropy (ent_coef_auto).
  bool entCoefAuto = true;
  /// The fixed α, or α's initial value when it is learned (ent_coef, > 0).
  double entCoef = 1.0;
  /// Target entropy of the learned α in nats; 0 means −dim(A) (target_entropy).
  double targetEntropy = 0.0;
  /// Gradient steps between target-critic updates (target_update_interval, ≥ 1).
  int targetUpdateInterval = 1;
  /// Hidden layer widths of the actor and of each critic (net_arch).
  std::vector<int> netArch = {256, 256};
  /// Hidden activation (activation_fn).
  nn::Activation activationFn = nn::Activation::Relu;
  /// The feature extractor (extractor, conv, features_dim, extra_channels, learner_threads): with a CNN
  /// the critics share one trunk and the actor has its own.
  ExtractorSettings features;

  /// The loop settings the base class uses.
  const OffPolicySettings& loopSettings() const { return *this; }

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "Adam step size of the actor, the critics and the entropy coefficient.",
                           .min = 1e-7,
                           .max = 1.0,
                           .logScale = true,
                           .group = "Optimizer",
                           .when = ApplyWhen::Live});
    describeReplay(b);
    b.field(tau, {.key = "tau",
                  .label = "Target τ",
                  .help = "Polyak coefficient of the target critics (1 copies the critics).",
                  .min = 1e-6,
                  .max = 1.0,
                  .logScale = true,
                  .group = "Targets",
                  .when = ApplyWhen::Live});
    b.field(gamma, {.key = "gamma",
                    .label = "Discount γ",
                    .help = "Discount factor per step.",
                    .min = 0.0,
                    .max = 1.0,
                    .group = "Targets"});
    describeSchedule(b);
    b.field(entCoefAuto, {.key = "ent_coef_auto",
                          .label = "Learn α",
                          .help = "Learn the entropy coefficient toward the target entropy (SB3's ent_coef='auto').",
                          .group = "Entropy"});
    b.field(entCoef,
            {.key = "ent_coef",
             .label = "Entropy coefficient α",
             .help = "The fixed entropy coefficient, or the learned one's initial value (an edit restarts it there).",
             .min = 1e-8,
             .max = 1e3,
             .logScale = true,
             .group = "Entropy",
             .when = ApplyWhen::Live});
    b.field(targetEntropy, {.key = "target_entropy",
                            .label = "Target entropy",
                            .help = "Entropy the learned α aims for, in nats; 0 uses -dim(A).",
                            .min = -1e3,
                            .max = 1e3,
                            .unit = "nats",
                            .group = "Entropy"});
    b.field(targetUpdateInterval, {.key = "target_update_interval",
                                   .label = "Target interval",
                                   .help = "Gradient steps between Polyak updates of the target critics.",
                                   .min = 1,
                                   .max = 1e7,
                                   .unit = "updates",
                                   .group = "Targets",
                                   .when = ApplyWhen::Live});
    b.field(netArch, {.key = "net_arch",
                      .label = "Hidden layers",
                      .help = "Hidden layer widths of the actor and of each critic.",
                      .min = 1,
                      .max = 4096,
                      .group = "Network"});
    b.enumField(activationFn,
                {.key = "activation_fn", .label = "Activation", .help = "Hidden-layer activation.", .group = "Network"},
                nn::activationChoices());
    features.describeExtractor(b);
  }
};

/// Soft Actor-Critic (Haarnoja et al. 2018) with twin critics, Polyak target critics and
/// automatic entropy tuning, with SB3's defaults. Needs a Box action space with finite bounds.
class SacAlgorithm final : public OffPolicyAlgorithm {
 public:
  /// Builds actor, critics, targets and optimizers for a behaviour; `seed` drives everything random.
  SacAlgorithm(const SacConfig& config, const BehaviourInfo& behaviour, std::uint64_t seed);

  /// tanh(μ(s)) rescaled to the bounds; uses no randomness.
  void predict(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) override;
  void setParams(const ParamSet& params) override;
  const ParamSet& params() const override { return m_params; }
  PolicyExport exportPolicy() const override;
  /// The actor, the critics' shared trunk and both critics, for the divergence guard.
  std::vector<ParameterBlock> parameterBlocks() const override {
    return {networkBlock("actor", m_actor), networkBlock("critic_trunk", m_criticTrunk), networkBlock("q1", m_q1),
            networkBlock("q2", m_q2)};
  }
  UpdateStats scheduleValues() const override;

  /// The current entropy coefficient α.
  float entropyCoefficient() const;
  /// The networks, for tests and export.
  const nn::Network& actor() const { return m_actor; }
  const nn::Network& critic(int k) const { return k == 0 ? m_q1 : m_q2; }
  /// The critics' shared CNN trunk (no layers for the MLP extractor).
  const nn::Network& criticTrunk() const { return m_criticTrunk; }

 protected:
  void explore(const Eigen::MatrixXf& observations, Eigen::MatrixXf& bufferActions) override;
  void train(int gradientSteps, const TrainingProgress& progress, std::vector<double>& phase) override;
  void saveModel(core::BinaryWriter& out) const override;
  void loadModel(core::BinaryReader& in) override;

 private:
  void fillNoise(Eigen::MatrixXf& noise);
  void assembleCriticInput(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions, Eigen::MatrixXf& input);
  bool hasTrunk() const { return !m_criticTrunk.layers().empty(); }

  SacConfig m_config;
  ParamSet m_params;
  float m_targetEntropy;
  // Statistics of a phase (means over its gradient steps).
  int m_statActorLoss, m_statCriticLoss, m_statEntCoef, m_statEntCoefLoss, m_statLearningRate, m_statUpdates;

  nn::SharedWorkerPool m_workers;  // learner_threads > 1: the pool every network splits its batch over
  nn::Network m_actor;             // s → [μ; raw log σ] (2A outputs), its own CNN trunk first when there is one
  nn::Network m_actingActor;       // copy of m_actor used by act() and predict(), synced after each phase
  nn::Network m_criticTrunk;       // s → features, shared by both critics (empty for the MLP extractor)
  nn::Network m_q1, m_q2;          // [features (or s); a] → Q
  nn::Network m_criticTrunkTarget, m_q1Target, m_q2Target;
  nn::Optimizer m_actorOptimizer;
  nn::Optimizer m_q1Optimizer, m_q2Optimizer;
  nn::Optimizer m_criticTrunkOptimizer;
  nn::Optimizer m_entCoefOptimizer;
  nn::Vector m_logEntCoef;  // log α (1 element)
  nn::Vector m_logEntCoefGradient;

  // Per-update buffers, sized by batch size.
  ReplayBatch m_batch;
  Eigen::MatrixXf m_noise, m_nextNoise;
  SquashedGaussian m_policy, m_nextPolicy;
  Eigen::MatrixXf m_criticInput, m_nextCriticInput;
  Eigen::MatrixXf m_targets;       // y (1 × batch)
  Eigen::MatrixXf m_gradQ;         // ∂L/∂Q (1 × batch)
  Eigen::MatrixXf m_gradFeatures;  // ∂L/∂features of the critic trunk, summed over both critics
  Eigen::MatrixXf m_gradActorOutput;
  SacActorObjective m_actorObjective;
  // Acting buffers, sized by agent count.
  Eigen::MatrixXf m_actNoise;
  SquashedGaussian m_actPolicy;
  Eigen::MatrixXf m_predictActions;
};

/// Registers "sac".
void registerSac(AlgorithmRegistry& registry);

}  // namespace dojo::rl
