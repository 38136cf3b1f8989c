#pragma once
// The single-agent environment contract, in the style of Gymnasium.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/camera_frame.h"
#include "core/base/external_push.h"
#include "core/base/render_description.h"
#include "core/env/reward_term.h"
#include "core/env/space.h"
#include "core/params/param_set.h"

namespace dojo::core {

/// What one step returns. Reused between steps so stepping allocates nothing.
struct StepResult {
  /// Observation after the step.
  Eigen::VectorXf observation;
  /// Σ weight · term for this step.
  double reward = 0.0;
  /// The episode reached a terminal state of the MDP (no bootstrapping past it).
  bool terminated = false;
  /// The episode was cut short (time limit); bootstrapping from `observation` is correct.
  bool truncated = false;
  /// Unweighted reward term values, in the order of Env::rewardTerms().
  Eigen::VectorXd rewardTerms;
  /// For scenes that define success: true on the step that achieves it.
  bool success = false;
  /// Non-empty when a physics bound ended the episode on this step (what exceeded which bound, e.g.
  /// "body 'cube' speed 3.1e+04 m/s > 1000"); the scene then sets `truncated`. VecEnv clears it
  /// before every step, treats the step's non-finite reward and terms as 0 and keeps the observation
  /// before the step as the final one, so a blown-up world cannot poison a learner.
  std::string instability;
};

/// A single-agent environment. Scenes implement this; wrappers (time limit, ...) decorate it.
/// An Env is not thread-safe; each worker owns its own copies.
class Env {
 public:
  virtual ~Env() = default;

  /// The observation space.
  virtual const Space& observationSpace() const = 0;
  /// The action space.
  virtual const Space& actionSpace() const = 0;
  /// The scene's reward terms, fixed for the env's lifetime.
  virtual const std::vector<RewardTermSpec>& rewardTerms() const = 0;
  /// True when the scene reports success (then metrics.csv has a success column).
  virtual bool definesSuccess() const { return false; }

  /// Starts an episode. With a seed the env's random stream is re-seeded first (as Gymnasium's
  /// reset(seed=...)); without one it continues. Writes the first observation.
  virtual void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) = 0;
  /// Advances one step with an action from actionSpace(); fills `out` (reward = Σ weight · term).
  virtual void step(const Eigen::VectorXf& action, StepResult& out) = 0;

  /// Sets the reward weights (one per term, same order); used at the next step.
  void setRewardWeights(const Eigen::VectorXd& weights) { m_rewardWeights = weights; }
  /// The current reward weights.
  const Eigen::VectorXd& rewardWeights() const { return m_rewardWeights; }

  /// Applies changed scene parameters; called between episodes (NextEpisode semantics).
  virtual void setParams(const ParamSet& params) {}

  /// The complete dynamic state (including the random stream) as bytes.
  virtual std::string snapshot() const = 0;
  /// Restores a snapshot() of an env of the same scene and parameters; later steps then
  /// reproduce the original trajectory exactly. Throws InputError on a malformed snapshot.
  virtual void restore(const std::string& snapshot) = 0;

  /// What to draw.
  virtual RenderDescription renderDescription() const { return {}; }
  /// Where everything is now, indexed like renderDescription().bodies.
  virtual void poses(PoseSnapshot& out) const { out.poses.clear(); }
  /// What the scene's cameras saw at the last reset or step (empty for scenes without cameras).
  virtual void cameraFrames(std::vector<CameraFrame>& out) const { out.clear(); }
  /// Applies an external force to a drawable during the next step only (the studio's push);
  /// returns false when the scene has no physics to push (the default) or the index is no body.
  virtual bool applyPush(const ExternalPush& push) { return false; }

 protected:
  /// Σ weight · term, for implementations of step().
  double weightedReward(const Eigen::VectorXd& terms) const { return m_rewardWeights.dot(terms); }

  Eigen::VectorXd m_rewardWeights;
};

}  // namespace dojo::core
