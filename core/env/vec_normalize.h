#pragma once
// Observation and reward normalization over another AgentBatchEnv (SB3's VecNormalize semantics).

#include <memory>
#include <vector>

#include "core/env/agent_batch_env.h"
#include "core/env/running_mean_std.h"

namespace dojo::core {

/// What to normalize and how; the defaults are Stable-Baselines3's.
struct NormalizeOptions {
  /// Normalize observations with running mean/std (needs a Box observation space).
  bool observation = false;
  /// Scale rewards by the running std of the discounted return.
  bool reward = false;
  /// Normalized observations are clipped to ±clipObs (> 0).
  double clipObs = 10.0;
  /// Normalized rewards are clipped to ±clipReward (> 0).
  double clipReward = 10.0;
  /// Discount of the return whose variance scales rewards, in [0, 1].
  double gamma = 0.99;
  /// Added to variances before the square root, > 0.
  double epsilon = 1e-8;
};

/// One behaviour's normalization statistics, as needed to normalize inputs of an exported model.
struct NormalizerStatistics {
  /// Observations were normalized as clip((x − obsMean) / sqrt(obsVar + epsilon), ±clipObs).
  bool normalizeObservation = false;
  Eigen::VectorXd obsMean;
  Eigen::VectorXd obsVar;
  double obsCount = 0.0;
  double clipObs = 10.0;
  /// Rewards were divided by sqrt(returnVar + epsilon) and clipped to ±clipReward.
  bool normalizeReward = false;
  double returnMean = 0.0;
  double returnVar = 1.0;
  double returnCount = 0.0;
  double clipReward = 10.0;
  double gamma = 0.99;
  double epsilon = 1e-8;
};

/// Decorates an AgentBatchEnv: each behaviour gets its own running statistics of observations and
/// of the discounted return. Observations (and finalObservations) are normalized and clipped, rewards
/// scaled and clipped; rawRewards and EpisodeSummary stay as the scene reported them. With training
/// off, statistics are frozen (evaluation). Statistics are part of save()/load().
class VecNormalize final : public AgentBatchEnv {
 public:
  /// Wraps `inner` (not null); throws InputError when observation normalization is asked for a
  /// behaviour whose observation space is not a Box, or an option is out of range.
  VecNormalize(std::unique_ptr<AgentBatchEnv> inner, NormalizeOptions options);

  int numBehaviours() const override { return m_inner->numBehaviours(); }
  /// The inner behaviour, with the observation space set to Box(±clipObs) when normalizing it.
  const BehaviourInfo& behaviour(int b) const override { return m_behaviours.at(static_cast<std::size_t>(b)).info; }
  AgentBatch& batch(int b) override { return m_behaviours.at(static_cast<std::size_t>(b)).batch; }

  /// Resets the inner env and the discounted returns; the first observations update the statistics.
  void reset(std::uint64_t seed) override;
  /// Steps the inner env, updates the statistics (training only) and writes the normalized batch.
  void step() override;

  void setRewardWeights(int b, const Eigen::VectorXd& weights) override { m_inner->setRewardWeights(b, weights); }
  void setSceneParams(const ParamSet& params) override { m_inner->setSceneParams(params); }

  /// The inner env's state, then per behaviour the statistics, returns and current observations.
  void save(BinaryWriter& out) const override;
  void load(BinaryReader& in) override;

  RenderDescription renderDescription() const override { return m_inner->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_inner->poses(out); }
  bool applyPush(const ExternalPush& push) override { return m_inner->applyPush(push); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_inner->cameraFrames(out); }

  /// Whether statistics are updated (true while training, false to freeze them for evaluation).
  void setTraining(bool training) { m_training = training; }
  bool training() const { return m_training; }
  /// The options in use.
  const NormalizeOptions& options() const { return m_options; }
  /// Behaviour b's statistics (for model export and for syncing an evaluation env).
  NormalizerStatistics statistics(int b) const;
  /// Replaces behaviour b's statistics, e.g. with a training env's; sizes must match.
  void setStatistics(int b, const NormalizerStatistics& stats);
  /// The wrapped env.
  AgentBatchEnv& inner() { return *m_inner; }

 private:
  struct Behaviour {
    BehaviourInfo info;
    AgentBatch batch;
    RunningMeanStd obsRms;
    RunningMeanStd returnRms;
    // Discounted return per agent, one row so it is a batch of 1-element samples.
    Eigen::MatrixXd returns;
    // sqrt(obsVar + epsilon), refreshed whenever the observation statistics change.
    Eigen::VectorXd obsStd;
  };

  void refreshStd(Behaviour& behaviour) const;
  void normalizeColumn(const Behaviour& behaviour, const Eigen::MatrixXf& raw, Eigen::MatrixXf& out,
                       Eigen::Index column) const;
  void normalizeAll(const Behaviour& behaviour, const Eigen::MatrixXf& raw, Eigen::MatrixXf& out) const;
  void takeStep(Behaviour& behaviour, AgentBatch& inner);

  std::unique_ptr<AgentBatchEnv> m_inner;
  NormalizeOptions m_options;
  bool m_training = true;
  std::vector<Behaviour> m_behaviours;
};

/// `env` as a VecNormalize when it is one (the pipeline puts the normalizer outermost), else nullptr.
VecNormalize* findNormalizer(AgentBatchEnv& env);

}  // namespace dojo::core
