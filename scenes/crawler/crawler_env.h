#pragma once
// The crawler scene: ML-Agents' Crawler quadruped learning to walk to a target, as in the seed
// article's Unity setup (one behaviour, 25 agents). Single-agent env and the shared-world batch env.

#include <memory>
#include <optional>
#include <vector>

#include "core/env/agent_batch_env.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "scenes/crawler/crawler_arena.h"

namespace dojo::scenes {

/// The config a run's scene parameters describe, with the scene file's `params:` applied where the
/// run kept the default; also returns the loaded scene file.
CrawlerSceneConfig crawlerConfigFrom(const core::ParamSet& params, sim::SceneDescription& scene);

/// One crawler in its own world. Observation Box(158), action Box(20) in [−1, 1], reward terms
/// vel_look, encourage, body_pos, goal, fall; success = the target touched. It does not truncate:
/// the env pipeline applies max_episode_steps.
class CrawlerEnv final : public core::Env {
 public:
  CrawlerEnv(const sim::SceneDescription& scene, const CrawlerSceneConfig& config);

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }
  bool definesSuccess() const override { return true; }

  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;
  void setParams(const core::ParamSet& params) override;

  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  core::RenderDescription renderDescription() const override { return m_arena->renderDescription(1); }
  void poses(core::PoseSnapshot& out) const override { m_arena->poses(1, out.poses); }

  /// The arena (tests, benchmarks).
  CrawlerArena& arena() { return *m_arena; }

 private:
  std::unique_ptr<CrawlerArena> m_arena;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;
  Eigen::MatrixXf m_action;
  std::vector<CrawlerStepOutcome> m_outcomes;
};

/// `numAgents` crawlers of one behaviour ("Crawler") in one shared world: no cross-collisions,
/// each agent its own random stream, target and episode; auto-reset and max_episode_steps here.
class CrawlerBatchEnv final : public core::AgentBatchEnv {
 public:
  CrawlerBatchEnv(const sim::SceneDescription& scene, const CrawlerSceneConfig& config, int numAgents);

  int numBehaviours() const override { return 1; }
  const core::BehaviourInfo& behaviour(int) const override { return m_info; }
  core::AgentBatch& batch(int) override { return m_batch; }

  /// Agent i's first episode is seeded with seed + i; later resets continue its stream.
  void reset(std::uint64_t seed) override;
  void step() override;

  void setRewardWeights(int, const Eigen::VectorXd& weights) override;
  void setSceneParams(const core::ParamSet& params) override;

  void save(core::BinaryWriter& out) const override;
  void load(core::BinaryReader& in) override;

  /// The floor and the first `drawnAgents()` crawlers with their targets.
  core::RenderDescription renderDescription() const override { return m_arena->renderDescription(m_drawn); }
  void poses(core::PoseSnapshot& out) const override { m_arena->poses(m_drawn, out.poses); }
  /// How many agents the drawing shows (1..numAgents; all by default).
  int drawnAgents() const { return m_drawn; }
  void setDrawnAgents(int count);

  CrawlerArena& arena() { return *m_arena; }

 private:
  struct Episode {
    long long steps = 0;
    double episodeReturn = 0.0;
    bool success = false;
    Eigen::VectorXd termSums;
  };
  void finish(int agent, bool truncated);

  std::unique_ptr<CrawlerArena> m_arena;
  core::BehaviourInfo m_info;
  core::AgentBatch m_batch;
  Eigen::VectorXd m_weights;
  std::vector<Episode> m_episodes;
  std::vector<CrawlerStepOutcome> m_outcomes;
  std::vector<Eigen::VectorXd> m_spareTermSums;
  int m_drawn = 1;
};

/// Adds `crawler` to the scene registry.
void registerCrawler(core::SceneRegistry& registry);

}  // namespace dojo::scenes
