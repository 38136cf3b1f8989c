// The crawler scene (crawler spec §1, §2, §3): the single-agent env, the shared-world batch env
// and the registration.
//
// 1. Both are thin layers over CrawlerArena, which owns the world and every agent's task state.
// 2. The single-agent env is an arena of one; sessions with n_envs copies either join such envs in
//    a VecEnv (world_mode: separate, a world each) or run one arena of n agents (world_mode:
//    shared, the default: bench_crawler measured it faster).
// 3. The batch env does what the pipeline does for plain envs: auto-reset, max_episode_steps
//    truncation and the per-episode summaries (return, length, success = the target touched).
#include "scenes/crawler/crawler_env.h"

#include <stdexcept>

#include "core/env/rng_state_io.h"
#include "core/env/time_limit_env.h"
#include "core/env/vec_env.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSnapshotVersion = 1;
constexpr std::uint32_t kBatchSaveVersion = 1;
constexpr const char* kBehaviourName = "Crawler";

core::Space crawlerObservationSpace() {
  const float inf = std::numeric_limits<float>::infinity();
  return core::Space::box(Eigen::VectorXf::Constant(kCrawlerObservationSize, -inf),
                          Eigen::VectorXf::Constant(kCrawlerObservationSize, inf));
}
core::Space crawlerActionSpace() {
  return core::Space::box(Eigen::VectorXf::Constant(kCrawlerActionSize, -1.0f),
                          Eigen::VectorXf::Constant(kCrawlerActionSize, 1.0f));
}
Eigen::VectorXd termVector(const CrawlerStepOutcome& outcome) {
  return Eigen::Map<const Eigen::VectorXd>(outcome.terms.data(), kCrawlerTermCount);
}
}  // namespace

CrawlerSceneConfig crawlerConfigFrom(const core::ParamSet& params, sim::SceneDescription& scene) {
  const std::string file = params.has("scene_file") ? std::get<std::string>(params.value("scene_file")) : std::string();
  scene = loadCrawlerScene(file);
  core::ParamSet merged = params;
  sim::applySceneParams(scene, merged);
  return core::configFrom<CrawlerSceneConfig>(merged);
}

// ---------------------------------------------------------------------------------------------
// One agent.

CrawlerEnv::CrawlerEnv(const sim::SceneDescription& scene, const CrawlerSceneConfig& config)
    : m_arena(std::make_unique<CrawlerArena>(scene, config, 1)),
      m_observationSpace(crawlerObservationSpace()),
      m_actionSpace(crawlerActionSpace()),
      m_rewardTerms(crawlerRewardTerms()),
      m_action(Eigen::MatrixXf::Zero(kCrawlerActionSize, 1)) {
  m_rewardWeights = Eigen::VectorXd::Ones(kCrawlerTermCount);
}

void CrawlerEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  m_arena->resetAgent(0, seed ? &*seed : nullptr);
  observation.resize(kCrawlerObservationSize);
  m_arena->observe(0, observation);
}

void CrawlerEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  m_action.col(0) = action;
  m_arena->step(m_action, m_outcomes);
  const CrawlerStepOutcome& outcome = m_outcomes.front();
  out.observation.resize(kCrawlerObservationSize);
  m_arena->observe(0, out.observation);
  out.rewardTerms = termVector(outcome);
  out.reward = weightedReward(out.rewardTerms);
  out.terminated = outcome.terminated;
  out.truncated = false;
  out.success = outcome.goal;
}

void CrawlerEnv::setParams(const core::ParamSet& params) {
  m_arena->setConfig(core::configFrom<CrawlerSceneConfig>(params));
}

std::string CrawlerEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  m_arena->save(out);
  return out.bytes();
}

void CrawlerEnv::restore(const std::string& snapshot) {
  // Validate on the current state's copy first, so a bad snapshot leaves this env untouched.
  core::BinaryWriter current;
  m_arena->save(current);
  try {
    core::BinaryReader in(snapshot, "crawler snapshot");
    if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("crawler snapshot version");
    m_arena->load(in);
    if (!in.atEnd()) in.corrupt("trailing bytes");
  } catch (...) {
    core::BinaryReader back(current.bytes(), "crawler state");
    m_arena->load(back);
    throw;
  }
}

// ---------------------------------------------------------------------------------------------
// Many agents, one world.

CrawlerBatchEnv::CrawlerBatchEnv(const sim::SceneDescription& scene, const CrawlerSceneConfig& config, int numAgents)
    : m_arena(std::make_unique<CrawlerArena>(scene, config, numAgents)), m_drawn(numAgents) {
  if (numAgents < 1) throw core::InputError({.key = "trainer.n_envs"}, "must be at least 1");
  m_info.name = kBehaviourName;
  m_info.observationSpace = crawlerObservationSpace();
  m_info.actionSpace = crawlerActionSpace();
  m_info.numAgents = numAgents;
  m_info.rewardTerms = crawlerRewardTerms();
  m_info.definesSuccess = true;
  m_batch.observations = Eigen::MatrixXf::Zero(kCrawlerObservationSize, numAgents);
  m_batch.actions = Eigen::MatrixXf::Zero(kCrawlerActionSize, numAgents);
  m_batch.rewards = Eigen::VectorXf::Zero(numAgents);
  m_batch.rawRewards = Eigen::VectorXf::Zero(numAgents);
  m_batch.terminated.assign(static_cast<std::size_t>(numAgents), 0);
  m_batch.truncated.assign(static_cast<std::size_t>(numAgents), 0);
  m_batch.finalObservations = Eigen::MatrixXf::Zero(kCrawlerObservationSize, numAgents);
  m_batch.rewardTerms = Eigen::MatrixXd::Zero(kCrawlerTermCount, numAgents);
  m_batch.finishedEpisodes.reserve(static_cast<std::size_t>(numAgents));
  m_weights = Eigen::VectorXd::Ones(kCrawlerTermCount);
  m_episodes.resize(static_cast<std::size_t>(numAgents));
  for (Episode& episode : m_episodes) episode.termSums = Eigen::VectorXd::Zero(kCrawlerTermCount);
  for (int i = 0; i < numAgents; ++i) m_spareTermSums.push_back(Eigen::VectorXd::Zero(kCrawlerTermCount));
}

void CrawlerBatchEnv::setDrawnAgents(int count) { m_drawn = std::clamp(count, 1, m_arena->numAgents()); }

void CrawlerBatchEnv::reset(std::uint64_t seed) {
  for (auto& summary : m_batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
  m_batch.finishedEpisodes.clear();
  m_batch.rewards.setZero();
  m_batch.rawRewards.setZero();
  m_batch.rewardTerms.setZero();
  m_batch.finalObservations.setZero();
  std::fill(m_batch.terminated.begin(), m_batch.terminated.end(), 0);
  std::fill(m_batch.truncated.begin(), m_batch.truncated.end(), 0);
  for (int i = 0; i < m_arena->numAgents(); ++i) {
    const std::uint64_t agentSeed = seed + static_cast<std::uint64_t>(i);
    m_arena->resetAgent(i, &agentSeed);
    m_arena->observe(i, m_batch.observations.col(i));
    m_episodes[static_cast<std::size_t>(i)] = {.termSums = Eigen::VectorXd::Zero(kCrawlerTermCount)};
  }
}

void CrawlerBatchEnv::finish(int i, bool truncated) {
  // Report the episode with a pooled term vector, then start the agent's next one.
  Episode& episode = m_episodes[static_cast<std::size_t>(i)];
  m_batch.finalObservations.col(i) = m_batch.observations.col(i);
  core::EpisodeSummary summary;
  if (!m_spareTermSums.empty()) {
    summary.termSums = std::move(m_spareTermSums.back());
    m_spareTermSums.pop_back();
  }
  summary.termSums = episode.termSums;
  summary.agent = i;
  summary.episodeReturn = episode.episodeReturn;
  summary.length = episode.steps;
  summary.success = episode.success;
  summary.truncated = truncated;
  m_batch.finishedEpisodes.push_back(std::move(summary));
  m_arena->resetAgent(i, nullptr);
  m_arena->observe(i, m_batch.observations.col(i));
  episode.steps = 0;
  episode.episodeReturn = 0.0;
  episode.success = false;
  episode.termSums.setZero();
}

void CrawlerBatchEnv::step() {
  for (auto& summary : m_batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
  m_batch.finishedEpisodes.clear();
  m_arena->step(m_batch.actions, m_outcomes);
  const long long limit = m_arena->config().maxEpisodeSteps;
  for (int i = 0; i < m_arena->numAgents(); ++i) {
    // Score, observe, and end the episode on a fall, the seed's goal or the time limit.
    const CrawlerStepOutcome& outcome = m_outcomes[static_cast<std::size_t>(i)];
    Episode& episode = m_episodes[static_cast<std::size_t>(i)];
    const auto k = static_cast<std::size_t>(i);
    const Eigen::VectorXd terms = termVector(outcome);
    const double reward = m_weights.dot(terms);
    ++episode.steps;
    episode.episodeReturn += reward;
    episode.termSums += terms;
    episode.success = episode.success || outcome.goal;
    const bool truncated = !outcome.terminated && episode.steps >= limit;
    m_batch.rewards[i] = static_cast<float>(reward);
    m_batch.rawRewards[i] = static_cast<float>(reward);
    m_batch.rewardTerms.col(i) = terms;
    m_batch.terminated[k] = outcome.terminated;
    m_batch.truncated[k] = truncated;
    m_arena->observe(i, m_batch.observations.col(i));
    if (outcome.terminated || truncated) finish(i, truncated);
  }
}

void CrawlerBatchEnv::setRewardWeights(int, const Eigen::VectorXd& weights) {
  if (weights.size() != kCrawlerTermCount)
    throw core::InputError({.key = "reward.weights"}, "expected " + std::to_string(kCrawlerTermCount) +
                                                          " weights, got " + std::to_string(weights.size()));
  m_weights = weights;
}

void CrawlerBatchEnv::setSceneParams(const core::ParamSet& params) {
  m_arena->setConfig(core::configFrom<CrawlerSceneConfig>(params));
}

void CrawlerBatchEnv::save(core::BinaryWriter& out) const {
  out.write<std::uint32_t>(kBatchSaveVersion);
  m_arena->save(out);
  for (const Episode& episode : m_episodes) {
    out.write<std::int64_t>(episode.steps);
    out.write<double>(episode.episodeReturn);
    out.write<std::uint8_t>(episode.success);
    out.writeMatrix(episode.termSums);
  }
  out.writeMatrix(m_batch.observations);
}

void CrawlerBatchEnv::load(core::BinaryReader& in) {
  if (in.read<std::uint32_t>() != kBatchSaveVersion) in.corrupt("crawler batch state version");
  m_arena->load(in);
  for (Episode& episode : m_episodes) {
    episode.steps = in.read<std::int64_t>();
    episode.episodeReturn = in.read<double>();
    episode.success = in.read<std::uint8_t>() != 0;
    episode.termSums = in.readMatrix<Eigen::VectorXd>(kCrawlerTermCount, 1);
  }
  m_batch.observations = in.readMatrix<Eigen::MatrixXf>(m_batch.observations.rows(), m_batch.observations.cols());
  for (auto& summary : m_batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
  m_batch.finishedEpisodes.clear();
  std::fill(m_batch.terminated.begin(), m_batch.terminated.end(), 0);
  std::fill(m_batch.truncated.begin(), m_batch.truncated.end(), 0);
}

// ---------------------------------------------------------------------------------------------
// Registration.

void registerCrawler(core::SceneRegistry& registry) {
  registry.add({.id = "crawler",
                .displayName = "Crawler quadruped",
                .description =
                    "ML-Agents' Crawler in Bullet: a four-legged sphere learns to walk to a target at 15 m/s, one "
                    "behaviour of many agents; reproduces the seed article's Unity crawler and its reward and "
                    "hyperparameter cycles.",
                .paramSpecs = [] { return core::paramSpecsOf<CrawlerSceneConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  sim::SceneDescription scene;
                  const CrawlerSceneConfig config = crawlerConfigFrom(params, scene);
                  return std::make_unique<CrawlerEnv>(scene, config);
                },
                .createBatch = [](const core::ParamSet& params, int numAgents) -> std::unique_ptr<core::AgentBatchEnv> {
                  sim::SceneDescription scene;
                  const CrawlerSceneConfig config = crawlerConfigFrom(params, scene);
                  if (numAgents < 1) throw core::InputError({.key = "trainer.n_envs"}, "must be at least 1");
                  if (config.worldMode == CrawlerWorldMode::Shared)
                    return std::make_unique<CrawlerBatchEnv>(scene, config, numAgents);
                  // A world per agent: plain envs with the pipeline's time limit, in a VecEnv.
                  std::vector<std::unique_ptr<core::Env>> copies;
                  copies.reserve(static_cast<std::size_t>(numAgents));
                  for (int i = 0; i < numAgents; ++i)
                    copies.push_back(std::make_unique<core::TimeLimitEnv>(std::make_unique<CrawlerEnv>(scene, config),
                                                                          config.maxEpisodeSteps));
                  return std::make_unique<core::VecEnv>(std::move(copies), kBehaviourName);
                },
                .defaultAlgorithm = "ppo"});
}

}  // namespace dojo::scenes
