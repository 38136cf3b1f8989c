// The bimanual reach scene, after Bachelor's thesis "Bimanual object grasping using a robotic
// simulator" (Comenius University, Bratislava), which trained one CACLA learner per iCub hand.
//
// 1. One Bullet world per env copy holds the humanoid, the table and the object, built from the
//    scene file (resources/scenes/bimanual_reach.yaml by default) in reach mode: no contacts.
// 2. A step sets the hand's motor targets from the action, runs action_substeps physics steps
//    (24 at 240 Hz: 0.1 s) and scores the palm's distance to the target (ArmReachTask).
// 3. The single-agent env trains one hand (the other keeps its start pose); the batch env runs
//    both hands of every world as two behaviours and does the auto-reset and time limit itself,
//    one hand at a time, so each hand's episodes are independent.
// 4. Snapshots hold the world's dynamic state, the task's target and the random stream; with no
//    contacts in reach mode, a restored env reproduces the trajectory bit for bit.
#include "scenes/bimanual_reach/bimanual_reach_env.h"

#include <stdexcept>

#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSnapshotVersion = 1;
constexpr std::uint32_t kSaveVersion = 1;
constexpr float kTargetRadius = 0.015f;

std::vector<core::RewardTermSpec> reachTerms() {
  return {{.key = "reach",
           .label = "Reach",
           .help = "f(d)²·sgn f(d) with f(d) = 1 − 2d/d_max, d the palm-to-target distance in m (in [−1, 1]).",
           .defaultWeight = 1.0}};
}

// Both arms at the configured start pose, without noise.
void startPose(BimanualWorld& world, const BimanualReachConfig& config) {
  ArmAngles start{};
  for (std::size_t j = 0; j < 4 && j < config.startPoseDeg.size(); ++j)
    start[j] = config.startPoseDeg[j] * std::numbers::pi / 180.0;
  world.resetArm(Hand::Left, start);
  world.resetArm(Hand::Right, start);
}

core::BodyVisual targetVisual(const char* name, const Eigen::Vector4f& color) {
  return {.name = name,
          .shape = core::BodyVisual::Shape::Sphere,
          .size = Eigen::Vector3f(kTargetRadius, 0, 0),
          .color = color};
}

core::Pose targetPose(const Eigen::Vector3f& position) {
  core::Pose pose;
  pose.position = position;
  return pose;
}
}  // namespace

BimanualReachConfig bimanualConfigFrom(const core::ParamSet& params, sim::SceneDescription& scene) {
  const std::string file = params.has("scene_file") ? std::get<std::string>(params.value("scene_file")) : std::string();
  scene = loadBimanualScene(file);
  core::ParamSet merged = params;
  sim::applySceneParams(scene, merged);
  return core::configFrom<BimanualReachConfig>(merged);
}

// ---------------------------------------------------------------------------------------------
// Single hand.

BimanualReachEnv::BimanualReachEnv(const sim::SceneDescription& scene, const BimanualReachConfig& config)
    : m_config(config) {
  m_world = std::make_unique<BimanualWorld>(scene, WorldMode::Reach);
  m_task = std::make_unique<ArmReachTask>(*m_world, config.hand == "left" ? Hand::Left : Hand::Right, scene, config);
  startPose(*m_world, config);
  m_observationSpace = m_task->observationSpace();
  m_actionSpace = ArmReachTask::actionSpace();
  m_rewardTerms = reachTerms();
  m_rewardWeights = Eigen::VectorXd::Ones(1);
}

void BimanualReachEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  if (seed) m_rng.reseed(*seed);
  m_task->reset(m_rng, observation);
}

void BimanualReachEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  // Action, physics, outcome.
  m_task->applyAction(action);
  for (int i = 0; i < m_config.actionSubsteps; ++i) m_world->world().step();
  double term = 0.0;
  const bool reached = m_task->evaluate(out.observation, term);
  out.rewardTerms.resize(1);
  out.rewardTerms[0] = term;
  out.reward = m_rewardWeights[0] * term;
  out.terminated = reached;
  out.truncated = false;
  out.success = reached;
}

void BimanualReachEnv::setParams(const core::ParamSet& params) {
  BimanualReachConfig next = core::configFrom<BimanualReachConfig>(params);
  next.sceneFile = m_config.sceneFile;
  next.hand = m_config.hand;
  next.neuronsPerAxis = m_config.neuronsPerAxis;
  m_task->setConfig(next);
  m_config = next;
}

std::string BimanualReachEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  m_world->world().saveState(out);
  m_task->save(out);
  core::writeRngState(out, m_rng);
  return out.bytes();
}

void BimanualReachEnv::restore(const std::string& snapshot) {
  // Validate on a scratch world first, so a bad snapshot leaves this env untouched.
  core::BinaryReader check(snapshot, "bimanual_reach snapshot");
  if (check.read<std::uint32_t>() != kSnapshotVersion) check.corrupt("bimanual_reach snapshot version");
  core::BinaryWriter current;
  m_world->world().saveState(current);
  const Eigen::Vector3f target = m_task->target();
  try {
    m_world->world().loadState(check);
    m_task->load(check);
    core::Rng rng;
    core::readRngState(check, rng);
    if (!check.atEnd()) check.corrupt("trailing bytes");
    m_rng = rng;
  } catch (...) {
    core::BinaryReader back(current.bytes(), "bimanual_reach state");
    m_world->world().loadState(back);
    m_task->setTarget(target);
    throw;
  }
}

core::RenderDescription BimanualReachEnv::renderDescription() const {
  core::RenderDescription description;
  description.bodies = m_world->world().visuals();
  description.bodies.push_back(targetVisual("target", Eigen::Vector4f(0.9f, 0.15f, 0.15f, 1.0f)));
  description.cameraTarget = Eigen::Vector3f(0.15f, 0.0f, 0.85f);
  description.cameraDistance = 1.4f;
  return description;
}

void BimanualReachEnv::poses(core::PoseSnapshot& out) const {
  m_world->world().poses(out.poses);
  out.poses.push_back(targetPose(m_task->target()));
}

// ---------------------------------------------------------------------------------------------
// Both hands, many worlds.

BimanualReachBatchEnv::BimanualReachBatchEnv(const sim::SceneDescription& scene, const BimanualReachConfig& config,
                                             int numAgents)
    : m_config(config) {
  if (numAgents < 1) throw core::InputError({.key = "trainer.n_envs"}, "must be at least 1");
  // Worlds, each with a task per hand.
  for (int i = 0; i < numAgents; ++i) {
    m_worlds.push_back(std::make_unique<BimanualWorld>(scene, WorldMode::Reach));
    startPose(*m_worlds.back(), config);
    for (int b = 0; b < 2; ++b) {
      Agent agent;
      agent.task = std::make_unique<ArmReachTask>(*m_worlds.back(), static_cast<Hand>(b), scene, config);
      m_agents.push_back(std::move(agent));
    }
  }
  // Behaviour facts and batches, sized once.
  const int obsDim = m_agents.front().task->observationSize();
  for (int b = 0; b < 2; ++b) {
    core::BehaviourInfo& info = m_info[static_cast<std::size_t>(b)];
    info.name = b == 0 ? "left_hand" : "right_hand";
    info.observationSpace = m_agents.front().task->observationSpace();
    info.actionSpace = ArmReachTask::actionSpace();
    info.numAgents = numAgents;
    info.rewardTerms = reachTerms();
    info.definesSuccess = true;
    core::AgentBatch& batch = m_batches[static_cast<std::size_t>(b)];
    batch.observations = Eigen::MatrixXf::Zero(obsDim, numAgents);
    batch.actions = Eigen::MatrixXf::Zero(4, numAgents);
    batch.rewards = Eigen::VectorXf::Zero(numAgents);
    batch.rawRewards = Eigen::VectorXf::Zero(numAgents);
    batch.terminated.assign(static_cast<std::size_t>(numAgents), 0);
    batch.truncated.assign(static_cast<std::size_t>(numAgents), 0);
    batch.finalObservations = Eigen::MatrixXf::Zero(obsDim, numAgents);
    batch.rewardTerms = Eigen::MatrixXd::Zero(1, numAgents);
    batch.finishedEpisodes.reserve(static_cast<std::size_t>(numAgents));
    m_weights[static_cast<std::size_t>(b)] = Eigen::VectorXd::Ones(1);
  }
  m_observation = Eigen::VectorXf::Zero(obsDim);
  m_action = Eigen::VectorXf::Zero(4);
  for (int i = 0; i < 2 * numAgents; ++i) m_spareTermSums.push_back(Eigen::VectorXd::Zero(1));
}

const core::BehaviourInfo& BimanualReachBatchEnv::behaviour(int b) const {
  if (b < 0 || b > 1) throw std::out_of_range("bimanual_reach has two behaviours");
  return m_info[static_cast<std::size_t>(b)];
}

core::AgentBatch& BimanualReachBatchEnv::batch(int b) {
  if (b < 0 || b > 1) throw std::out_of_range("bimanual_reach has two behaviours");
  return m_batches[static_cast<std::size_t>(b)];
}

void BimanualReachBatchEnv::startEpisode(int world, int hand) {
  // Pending parameters first, then a fresh episode for this hand only.
  Agent& agent = m_agents[static_cast<std::size_t>(2 * world + hand)];
  if (agent.paramsPending) {
    agent.task->setConfig(m_config);
    agent.paramsPending = false;
  }
  agent.task->reset(agent.rng, m_observation);
  m_batches[static_cast<std::size_t>(hand)].observations.col(world) = m_observation;
  agent.steps = 0;
  agent.episodeReturn = 0.0;
  agent.termSum = 0.0;
  agent.success = false;
}

void BimanualReachBatchEnv::reset(std::uint64_t seed) {
  for (core::AgentBatch& batch : m_batches) {
    for (auto& summary : batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
    batch.finishedEpisodes.clear();
    batch.rewards.setZero();
    batch.rawRewards.setZero();
    batch.rewardTerms.setZero();
    batch.finalObservations.setZero();
    std::fill(batch.terminated.begin(), batch.terminated.end(), 0);
    std::fill(batch.truncated.begin(), batch.truncated.end(), 0);
  }
  for (int i = 0; i < static_cast<int>(m_worlds.size()); ++i)
    for (int b = 0; b < 2; ++b) {
      if (!m_hasReset)
        m_agents[static_cast<std::size_t>(2 * i + b)].rng.reseed(seed + 2 * static_cast<std::uint64_t>(i) + b);
      startEpisode(i, b);
    }
  m_hasReset = true;
}

void BimanualReachBatchEnv::step() {
  if (!m_hasReset) throw std::logic_error("BimanualReachBatchEnv::step() before reset()");
  for (core::AgentBatch& batch : m_batches) {
    for (auto& summary : batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
    batch.finishedEpisodes.clear();
  }
  for (int i = 0; i < static_cast<int>(m_worlds.size()); ++i) {
    // Both hands act, the shared world advances, then each hand is scored on its own.
    for (int b = 0; b < 2; ++b) {
      m_action = m_batches[static_cast<std::size_t>(b)].actions.col(i);
      m_agents[static_cast<std::size_t>(2 * i + b)].task->applyAction(m_action);
    }
    for (int s = 0; s < m_config.actionSubsteps; ++s) m_worlds[static_cast<std::size_t>(i)]->world().step();
    for (int b = 0; b < 2; ++b) {
      Agent& agent = m_agents[static_cast<std::size_t>(2 * i + b)];
      core::AgentBatch& batch = m_batches[static_cast<std::size_t>(b)];
      const auto k = static_cast<std::size_t>(i);
      double term = 0.0;
      const bool reached = agent.task->evaluate(m_observation, term);
      const double reward = m_weights[static_cast<std::size_t>(b)][0] * term;
      ++agent.steps;
      agent.episodeReturn += reward;
      agent.termSum += term;
      agent.success |= reached;
      const bool truncated = !reached && agent.steps >= agent.task->config().maxEpisodeSteps;
      batch.rewards[i] = static_cast<float>(reward);
      batch.rawRewards[i] = static_cast<float>(reward);
      batch.rewardTerms(0, i) = term;
      batch.terminated[k] = reached;
      batch.truncated[k] = truncated;
      if (!reached && !truncated) {
        batch.observations.col(i) = m_observation;
        continue;
      }
      // The episode ends: report it with a pooled term vector and start the next one.
      batch.finalObservations.col(i) = m_observation;
      core::EpisodeSummary summary;
      if (!m_spareTermSums.empty()) {
        summary.termSums = std::move(m_spareTermSums.back());
        m_spareTermSums.pop_back();
      }
      summary.termSums.resize(1);
      summary.termSums[0] = agent.termSum;
      summary.agent = i;
      summary.episodeReturn = agent.episodeReturn;
      summary.length = agent.steps;
      summary.success = agent.success;
      summary.truncated = truncated;
      batch.finishedEpisodes.push_back(std::move(summary));
      startEpisode(i, b);
    }
  }
}

void BimanualReachBatchEnv::setRewardWeights(int b, const Eigen::VectorXd& weights) {
  behaviour(b);
  if (weights.size() != 1)
    throw core::InputError({.key = "reward.weights"}, "expected 1 weight, got " + std::to_string(weights.size()));
  m_weights[static_cast<std::size_t>(b)] = weights;
}

void BimanualReachBatchEnv::setSceneParams(const core::ParamSet& params) {
  BimanualReachConfig next = core::configFrom<BimanualReachConfig>(params);
  next.sceneFile = m_config.sceneFile;
  next.neuronsPerAxis = m_config.neuronsPerAxis;
  m_config = next;
  for (Agent& agent : m_agents) agent.paramsPending = true;
}

void BimanualReachBatchEnv::save(core::BinaryWriter& out) const {
  // Layout: version, shape, every world, every agent, the observations.
  out.write<std::uint32_t>(kSaveVersion);
  out.write<std::int64_t>(static_cast<std::int64_t>(m_worlds.size()));
  out.write<std::uint8_t>(m_hasReset);
  for (const auto& world : m_worlds) world->world().saveState(out);
  for (const Agent& agent : m_agents) {
    agent.task->save(out);
    core::writeRngState(out, agent.rng);
    out.write<std::int64_t>(agent.steps);
    out.write<double>(agent.episodeReturn);
    out.write<double>(agent.termSum);
    out.write<std::uint8_t>(agent.success);
  }
  for (const core::AgentBatch& batch : m_batches) out.writeMatrix(batch.observations);
}

void BimanualReachBatchEnv::load(core::BinaryReader& in) {
  if (in.read<std::uint32_t>() != kSaveVersion) in.corrupt("bimanual_reach state version");
  if (in.read<std::int64_t>() != static_cast<std::int64_t>(m_worlds.size())) in.corrupt("bimanual_reach world count");
  const bool hasReset = in.read<std::uint8_t>() != 0;
  for (auto& world : m_worlds) world->world().loadState(in);
  for (Agent& agent : m_agents) {
    agent.task->load(in);
    core::readRngState(in, agent.rng);
    agent.steps = in.read<std::int64_t>();
    agent.episodeReturn = in.read<double>();
    agent.termSum = in.read<double>();
    agent.success = in.read<std::uint8_t>() != 0;
  }
  for (core::AgentBatch& batch : m_batches) {
    batch.observations = in.readMatrix<Eigen::MatrixXf>(batch.observations.rows(), batch.observations.cols());
    for (auto& summary : batch.finishedEpisodes) m_spareTermSums.push_back(std::move(summary.termSums));
    batch.finishedEpisodes.clear();
    std::fill(batch.terminated.begin(), batch.terminated.end(), 0);
    std::fill(batch.truncated.begin(), batch.truncated.end(), 0);
  }
  m_hasReset = hasReset;
}

core::RenderDescription BimanualReachBatchEnv::renderDescription() const {
  core::RenderDescription description;
  description.bodies = m_worlds.front()->world().visuals();
  description.bodies.push_back(targetVisual("left_target", Eigen::Vector4f(0.15f, 0.75f, 0.25f, 1.0f)));
  description.bodies.push_back(targetVisual("right_target", Eigen::Vector4f(0.9f, 0.15f, 0.15f, 1.0f)));
  description.cameraTarget = Eigen::Vector3f(0.15f, 0.0f, 0.85f);
  description.cameraDistance = 1.4f;
  return description;
}

void BimanualReachBatchEnv::poses(core::PoseSnapshot& out) const {
  m_worlds.front()->world().poses(out.poses);
  out.poses.push_back(targetPose(m_agents[0].task->target()));
  out.poses.push_back(targetPose(m_agents[1].task->target()));
}

void registerBimanualReach(core::SceneRegistry& registry) {
  registry.add({.id = "bimanual_reach",
                .displayName = "Bimanual reach (iCub-like)",
                .description = "A child-size humanoid learns to reach targets with each hand, one learner per hand "
                               "(behaviours left_hand and right_hand); reproduces the reaching experiment of the "
                               "thesis 'Bimanual object grasping using a robotic simulator' in Bullet.",
                .paramSpecs = [] { return core::paramSpecsOf<BimanualReachConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  sim::SceneDescription scene;
                  const BimanualReachConfig config = bimanualConfigFrom(params, scene);
                  return std::make_unique<BimanualReachEnv>(scene, config);
                },
                .createBatch = [](const core::ParamSet& params, int numAgents) -> std::unique_ptr<core::AgentBatchEnv> {
                  sim::SceneDescription scene;
                  const BimanualReachConfig config = bimanualConfigFrom(params, scene);
                  return std::make_unique<BimanualReachBatchEnv>(scene, config, numAgents);
                },
                .defaultAlgorithm = "cacla"});
}

}  // namespace dojo::scenes
