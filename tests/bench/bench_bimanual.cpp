// Bimanual reach and grasp benchmark (issue 5): trains one CACLA learner per hand on the
// bimanual_reach scene, then prints
//   1. the thesis's Table 5.1: for each of the five target positions, the mean final palm-to-target
//      distance over 10 reach attempts of the trained right hand, per seed;
//   2. the last 100 training episodes' accumulated reward and success rate per hand, and the
//      deterministic actor's accumulated reward over full 30-step reaches (no early end);
//   3. grasp success over trials with objects of three widths at the trained position 5;
//   4. speed: 30-step episodes per minute for one hand headless (env only, and env + CACLA
//      learning), and physics steps/s of the scene's world beside a bare Bullet loop of the same robot.
//   5. diagnostics on request: --reachability (the closest each target can be reached over a grid
//      of joint angles), --greedy (where a perfect one-step reward maximiser ends), --trace (final
//      angles and actions of the trained actors), --curve (mean return per 100 training episodes).
// Usage: bench_bimanual [--seeds 1,2,3] [--steps N (per hand, default 60000)] [--grasp-trials N]
//                       [--skip-train] [--scene-file FILE] [--scene-set key=value]
//                       [--algo-set key=value] [--reachability] [--greedy] [--trace] [--curve]
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "app/app_catalog.h"
#include "core/env/env_factory.h"
#include "core/rl/common/algorithm.h"
#include "core/sim/humanoid_upper_body.h"
#include "core/sim/world.h"
#include "scenes/bimanual_reach/bimanual_grasp.h"
#include "scenes/bimanual_reach/bimanual_reach_env.h"
#include "tests/bench/bench_helpers.h"

namespace dojo {
namespace {

using bench::format;
using bench::nowSeconds;

// The scene file every env of this run uses (empty: the shipped one), and scene parameter overrides.
std::string g_sceneFile;
std::vector<std::pair<std::string, std::string>> g_sceneSets;
std::vector<std::pair<std::string, std::string>> g_algoSets;

struct Options {
  std::vector<int> seeds{1, 2, 3, 4, 5};
  long long stepsPerHand = 60000;
  int graspTrials = 20;
  bool skipTrain = false;
  bool reachability = false;
  bool trace = false;
  bool greedy = false;
  bool curve = false;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--seeds") {
      o.seeds.clear();
      std::stringstream list(next());
      for (std::string s; std::getline(list, s, ',');) o.seeds.push_back(std::stoi(s));
    } else if (a == "--steps")
      o.stepsPerHand = std::stoll(next());
    else if (a == "--grasp-trials")
      o.graspTrials = std::stoi(next());
    else if (a == "--skip-train")
      o.skipTrain = true;
    else if (a == "--reachability")
      o.reachability = true;
    else if (a == "--trace")
      o.trace = true;
    else if (a == "--greedy")
      o.greedy = true;
    else if (a == "--curve")
      o.curve = true;
    else if (a == "--scene-file")
      g_sceneFile = next();
    else if (a == "--scene-set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      if (eq != std::string::npos) g_sceneSets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (a == "--algo-set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      if (eq != std::string::npos) g_algoSets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    }
  }
  return o;
}

const core::SceneEntry& scene() { return app::appCatalog().scene("bimanual_reach"); }

// The scene's default parameters with the run's scene file.
core::ParamSet sceneParams() {
  core::ParamSet params(scene().paramSpecs());
  params.set("scene_file", g_sceneFile);
  for (const auto& [key, value] : g_sceneSets) params.setFromText(key, value);
  return params;
}

// The preset's algorithm parameters (resources/configs/bimanual_reach/cacla.yaml): the thesis's
// values except the exploration degradation (0.999 instead of 0.99 per episode) and the reward rule
// for N = 150 episodes (the thesis's Figure 5.1 value instead of its final 50); see the README.
core::ParamSet caclaParams() {
  const rl::AlgorithmEntry& entry = app::appCatalog().algorithm("cacla");
  core::ParamSet params(entry.paramSpecs());
  params.set("alpha", 0.1);
  params.set("beta", 0.1);
  params.set("gamma", 0.1);
  params.set("sigma", 0.25);
  params.set("sigma_decay", 0.999);
  params.set("reward_rule_episodes", 150LL);
  params.set("hidden_units", 20LL);
  for (const auto& [key, value] : g_algoSets) params.setFromText(key, value);
  return params;
}

struct Trained {
  std::vector<std::unique_ptr<rl::Algorithm>> learners;  // left, right
  std::vector<std::vector<double>> returns{2}, successes{2};
  double seconds = 0.0;
};

// Act, step, observe, update for both hands (the session's loop), until each hand took `steps` steps.
Trained train(int seed, long long steps) {
  Trained out;
  auto env = core::makeAgentBatchEnv(scene(), sceneParams(), {}, 1);
  const rl::AlgorithmEntry& entry = app::appCatalog().algorithm("cacla");
  for (int b = 0; b < 2; ++b)
    out.learners.push_back(entry.create(caclaParams(), env->behaviour(b), static_cast<std::uint64_t>(seed) * 7 + b));
  env->reset(static_cast<std::uint64_t>(seed));
  const double start = nowSeconds();
  for (long long t = 0; t < steps; ++t) {
    for (int b = 0; b < 2; ++b) out.learners[b]->act(env->batch(b).observations, env->batch(b).actions);
    env->step();
    for (int b = 0; b < 2; ++b) {
      rl::TrainingProgress progress;
      progress.steps = t + 1;
      progress.totalSteps = steps;
      out.learners[b]->observe(env->batch(b), progress);
      for (const auto& episode : env->batch(b).finishedEpisodes) {
        out.returns[b].push_back(episode.episodeReturn);
        out.successes[b].push_back(episode.success ? 1.0 : 0.0);
      }
      if (out.learners[b]->wantsUpdate()) out.learners[b]->update(progress);
    }
  }
  out.seconds = nowSeconds() - start;
  return out;
}

double tailMean(const std::vector<double>& values, std::size_t n) {
  if (values.empty()) return 0.0;
  const std::size_t k = std::min(n, values.size());
  return std::accumulate(values.end() - static_cast<long>(k), values.end(), 0.0) / static_cast<double>(k);
}

// The deterministic policy of a learner as a ReachPolicy.
scenes::ReachPolicy policyOf(rl::Algorithm& learner) {
  return [&learner](const Eigen::VectorXf& observation, Eigen::VectorXf& action) {
    Eigen::MatrixXf obs = observation;
    Eigen::MatrixXf act(4, 1);
    learner.predict(obs, act);
    action = act.col(0);
  };
}

// Table 5.1 for one hand: mean final distance (cm) at each target over `attempts` reaches.
std::vector<double> finalDistances(rl::Algorithm& learner, scenes::Hand hand, int attempts, std::uint64_t seed) {
  core::ParamSet params = sceneParams();
  params.set("hand", std::string(hand == scenes::Hand::Left ? "left" : "right"));
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  scenes::BimanualReachEnv env(description, config);
  const scenes::ReachPolicy policy = policyOf(learner);
  std::vector<double> out;
  Eigen::VectorXf obs, action(4);
  core::StepResult result;
  env.reset(seed, obs);
  for (const Eigen::Vector3f& target : env.task().targetSet()) {
    double sum = 0.0;
    for (int k = 0; k < attempts; ++k) {
      // A fresh episode from the start pose, aimed at this target.
      env.reset(std::nullopt, obs);
      env.task().setTarget(target);
      env.task().writeObservation(obs);
      for (int t = 0; t < config.maxEpisodeSteps; ++t) {
        policy(obs, action);
        env.step(action, result);
        obs = result.observation;
        if (result.terminated) break;
      }
      sum += env.task().distance();
    }
    out.push_back(100.0 * sum / attempts);
  }
  return out;
}

// The accumulated reward of full 30-step reaches of the deterministic actor (no early end: the
// tolerance is 0, so a hand that got there keeps collecting reward), mean over `attempts` reaches
// to each target; this is the thesis's "accumulated reward per episode" without exploration noise.
double fullEpisodeReturn(rl::Algorithm& learner, scenes::Hand hand, int attempts, std::uint64_t seed) {
  core::ParamSet params = sceneParams();
  params.set("hand", std::string(hand == scenes::Hand::Left ? "left" : "right"));
  params.set("tolerance", 0.0);
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  scenes::BimanualReachEnv env(description, config);
  const scenes::ReachPolicy policy = policyOf(learner);
  Eigen::VectorXf obs, action(4);
  core::StepResult result;
  env.reset(seed, obs);
  double sum = 0.0;
  int episodes = 0;
  for (const Eigen::Vector3f& target : env.task().targetSet())
    for (int k = 0; k < attempts; ++k, ++episodes) {
      env.reset(std::nullopt, obs);
      env.task().setTarget(target);
      env.task().writeObservation(obs);
      for (int t = 0; t < config.maxEpisodeSteps; ++t) {
        policy(obs, action);
        env.step(action, result);
        obs = result.observation;
        sum += result.reward;
      }
    }
  return sum / std::max(1, episodes);
}

// Grasp trials for three object widths at position 5 (the palms' trained grasp height).
void graspTable(rl::Algorithm& left, rl::Algorithm& right, int trials, int seed) {
  core::ParamSet params = sceneParams();
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  bench::Table table({"seed", "object (d × w × h, cm)", "successes", "rate", "mean reach error (cm)", "failures"});
  core::Rng rng(static_cast<std::uint64_t>(seed) + 1000);
  for (float width : {0.12f, 0.16f, 0.20f}) {
    int successes = 0;
    double reachError = 0.0;
    std::string failures;
    for (int trial = 0; trial < trials; ++trial) {
      // The object at the trained spot, jittered by up to ±1 cm.
      const float x = 0.22f + static_cast<float>(rng.uniform(-0.01, 0.01));
      const float y = static_cast<float>(rng.uniform(-0.01, 0.01));
      scenes::BimanualGrasp grasp(scenes::withObject(description, Eigen::Vector3f(0.10f, width, 0.10f), x, y), config,
                                  {});
      const scenes::GraspResult r = grasp.run(policyOf(left), policyOf(right));
      successes += r.success;
      reachError += 50.0 * (r.reachDistance[0] + r.reachDistance[1]);
      if (!r.success) failures += (failures.empty() ? "" : ",") + r.failure;
    }
    table.row({std::to_string(seed), format("10 × %.0f × 10", 100.0 * width), format("%d/%d", successes, trials),
               format("%.0f %%", 100.0 * successes / trials), format("%.2f", reachError / trials),
               failures.empty() ? "-" : failures});
  }
}

// A bare Bullet world with the same robot (same links, limits, motors), stepped directly.
double bareBulletStepsPerSecond(const sim::RobotSpec& spec, const sim::WorldSettings& settings, int steps) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81f));
  world.getSolverInfo().m_numIterations = settings.solverIterations;
  const int n = static_cast<int>(spec.links.size());
  btMultiBody body(n, 0.0f, btVector3(0, 0, 0), true, false);
  body.setBaseWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.85f)));
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  for (int i = 0; i < n; ++i) {
    const sim::LinkSpec& link = spec.links[static_cast<std::size_t>(i)];
    shapes.push_back(sim::makeCollisionShape(link.shape));
    btVector3 inertia;
    shapes.back()->calculateLocalInertia(link.mass, inertia);
    const btVector3 toJoint(link.parentToJoint.x(), link.parentToJoint.y(), link.parentToJoint.z());
    const btVector3 toCenter(link.jointToCenter.x(), link.jointToCenter.y(), link.jointToCenter.z());
    if (link.fixed)
      body.setupFixed(i, link.mass, inertia, link.parent, btQuaternion::getIdentity(), toJoint, toCenter, true);
    else
      body.setupRevolute(i, link.mass, inertia, link.parent, btQuaternion::getIdentity(),
                         btVector3(link.axis.x(), link.axis.y(), link.axis.z()), toJoint, toCenter, true);
  }
  body.finalizeMultiDof();
  body.setCanSleep(false);
  world.addMultiBody(&body);
  const auto dt = static_cast<float>(settings.timeStep);
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  for (int i = 0; i < n; ++i) {
    const sim::LinkSpec& link = spec.links[static_cast<std::size_t>(i)];
    if (link.fixed) continue;
    constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(&body, i, link.lower, link.upper));
    body.setJointPos(i, static_cast<btScalar>(std::clamp(0.0, link.lower, link.upper)));
    auto motor = std::make_unique<btMultiBodyJointMotor>(&body, i, 0, 0.0f, link.maxForce * dt);
    motor->setPositionTarget(static_cast<btScalar>(std::clamp(-0.3, link.lower, link.upper)), 0.3f);
    motor->setRhsClamp(link.maxSpeed);
    constraints.push_back(std::move(motor));
  }
  for (auto& c : constraints) world.addMultiBodyConstraint(c.get());
  // Colliders that touch nothing: without them Bullet puts the multibody in no island and skips
  // its constraints.
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  for (int i = 0; i < n; ++i) {
    colliders.push_back(std::make_unique<btMultiBodyLinkCollider>(&body, i));
    colliders.back()->setCollisionShape(shapes[static_cast<std::size_t>(i)].get());
    world.addCollisionObject(colliders.back().get(), 1 << 2, 0);
    body.getLink(i).m_collider = colliders.back().get();
  }
  const double start = nowSeconds();
  for (int s = 0; s < steps; ++s) world.stepSimulation(dt, 0, dt);
  const double seconds = nowSeconds() - start;
  // The motors must have driven every joint to its −0.3 rad target (same work as the scene's).
  double worst = 0.0;
  for (int i = 0; i < n; ++i)
    if (!spec.links[static_cast<std::size_t>(i)].fixed)
      worst =
          std::max(worst, std::abs(body.getJointPos(i) - std::clamp(-0.3, spec.links[static_cast<std::size_t>(i)].lower,
                                                                    spec.links[static_cast<std::size_t>(i)].upper)));
  if (worst > 0.02) std::printf("(bare loop: motors off target by %.3f rad)\n", worst);
  for (auto& c : colliders) world.removeCollisionObject(c.get());
  for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
  world.removeMultiBody(&body);
  return steps / seconds;
}

// The closest each hand's palm centre gets to each of its targets over a grid of joint angles
// (kinematics only, every 2.5°), with the angles that get there: a target the arm cannot reach
// bounds its Table 5.1 distance from below.
void reachabilityTable() {
  core::ParamSet params = sceneParams();
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  scenes::BimanualWorld world(description, scenes::WorldMode::Reach);
  bench::Table table(
      {"hand", "target", "position (m)", "closest (cm)", "at pitch, roll, yaw, elbow (deg)", "start distance (cm)"});
  const double kDeg = std::numbers::pi / 180.0;
  const scenes::ArmAngles& lo = world.lowerLimits();
  const scenes::ArmAngles& hi = world.upperLimits();
  for (scenes::Hand hand : {scenes::Hand::Left, scenes::Hand::Right}) {
    scenes::ArmReachTask task(world, hand, description, config);
    // Every palm position of the grid once, then each target's nearest.
    std::vector<Eigen::Vector3f> palms;
    std::vector<scenes::ArmAngles> poses;
    const double step = 2.5 * kDeg;
    for (double a = lo[0]; a <= hi[0] + 1e-9; a += step)
      for (double b = lo[1]; b <= hi[1] + 1e-9; b += step)
        for (double c = lo[2]; c <= hi[2] + 1e-9; c += step)
          for (double d = lo[3]; d <= hi[3] + 1e-9; d += step) {
            world.resetArm(hand, {a, b, c, d});
            palms.push_back(world.palmPosition(hand));
            poses.push_back({a, b, c, d});
          }
    scenes::ArmAngles start{};
    for (std::size_t j = 0; j < 4; ++j) start[j] = config.startPoseDeg[j] * kDeg;
    world.resetArm(hand, start);
    const Eigen::Vector3f startPalm = world.palmPosition(hand);
    int index = 1;
    for (const Eigen::Vector3f& target : task.targetSet()) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < palms.size(); ++k)
        if ((palms[k] - target).squaredNorm() < (palms[best] - target).squaredNorm()) best = k;
      const scenes::ArmAngles& q = poses[best];
      table.row({hand == scenes::Hand::Left ? "left" : "right", std::to_string(index++),
                 format("%.3f, %.3f, %.3f", target.x(), target.y(), target.z()),
                 format("%.2f", 100.0 * (palms[best] - target).norm()),
                 format("%.1f, %.1f, %.1f, %.1f", q[0] / kDeg, q[1] / kDeg, q[2] / kDeg, q[3] / kDeg),
                 format("%.1f", 100.0 * (startPalm - target).norm())});
    }
  }
}

// A myopic oracle: from the start pose, each step moves the joints (kinematics only) to the best of
// a grid of changes within ±max_delta per joint, i.e. what a perfect one-step reward maximiser
// (γ ≈ 0) does; where it parks shows the reward's local optima inside the joint limits.
void greedyTable() {
  core::ParamSet params = sceneParams();
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  scenes::BimanualWorld world(description, scenes::WorldMode::Reach);
  const double kDeg = std::numbers::pi / 180.0;
  const scenes::ArmAngles& lo = world.lowerLimits();
  const scenes::ArmAngles& hi = world.upperLimits();
  const scenes::Hand hand = scenes::Hand::Right;
  scenes::ArmReachTask task(world, hand, description, config);
  bench::Table table({"target", "greedy distance after 5 / 10 / 30 / 100 steps (cm)", "final angles (deg)"});
  int index = 1;
  for (const Eigen::Vector3f& target : task.targetSet()) {
    scenes::ArmAngles q{};
    for (std::size_t j = 0; j < 4; ++j) q[j] = config.startPoseDeg[j] * kDeg;
    std::string distances;
    double d = 0.0;
    for (int t = 0; t < 100; ++t) {
      // Every change on a 5-point grid per joint (625 candidates), clamped to the limits.
      scenes::ArmAngles best = q;
      double bestD = 1e9;
      for (int c = 0; c < 625; ++c) {
        scenes::ArmAngles cand = q;
        int code = c;
        for (std::size_t j = 0; j < 4; ++j, code /= 5)
          cand[j] = std::clamp(q[j] + (code % 5 - 2) * 0.5 * config.maxDeltaDeg * kDeg, lo[j], hi[j]);
        world.resetArm(hand, cand);
        const double dc = (world.palmPosition(hand) - target).norm();
        if (dc < bestD) {
          bestD = dc;
          best = cand;
        }
      }
      q = best;
      d = bestD;
      if (t == 4 || t == 9 || t == 29) distances += format("%.1f / ", 100.0 * d);
    }
    distances += format("%.1f", 100.0 * d);
    table.row({std::to_string(index++), distances,
               format("%.1f, %.1f, %.1f, %.1f", q[0] / kDeg, q[1] / kDeg, q[2] / kDeg, q[3] / kDeg)});
  }
}

// One deterministic reach of a trained hand to each target: the final angles, the last action and
// the distance, to see where a policy parks.
void traceReaches(rl::Algorithm& learner, scenes::Hand hand) {
  core::ParamSet params = sceneParams();
  params.set("hand", std::string(hand == scenes::Hand::Left ? "left" : "right"));
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  scenes::BimanualReachEnv env(description, config);
  const scenes::ReachPolicy policy = policyOf(learner);
  const double kDeg = std::numbers::pi / 180.0;
  Eigen::VectorXf obs, action(4);
  core::StepResult result;
  env.reset(7, obs);
  bench::Table table(
      {"hand", "target", "distance after 5 / 10 / 30 steps (cm)", "final angles (deg)", "last action", "return"});
  int index = 1;
  for (const Eigen::Vector3f& target : env.task().targetSet()) {
    env.reset(std::nullopt, obs);
    env.task().setTarget(target);
    env.task().writeObservation(obs);
    std::string distances;
    double ret = 0.0;
    for (int t = 0; t < config.maxEpisodeSteps; ++t) {
      policy(obs, action);
      env.step(action, result);
      ret += result.reward;
      obs = result.observation;
      if (t == 4 || t == 9) distances += format("%.1f / ", 100.0 * env.task().distance());
      if (result.terminated) break;
    }
    distances += format("%.1f", 100.0 * env.task().distance());
    const scenes::ArmAngles q = env.world().angles(hand);
    table.row({hand == scenes::Hand::Left ? "left" : "right", std::to_string(index++), distances,
               format("%.1f, %.1f, %.1f, %.1f", q[0] / kDeg, q[1] / kDeg, q[2] / kDeg, q[3] / kDeg),
               format("%.2f, %.2f, %.2f, %.2f", action[0], action[1], action[2], action[3]), format("%.1f", ret)});
  }
}

void speedTable() {
  bench::Table table({"measure", "value"});
  // One hand, env only: 30-step episodes with random actions (tolerance 0: no early ends).
  core::ParamSet params = sceneParams();
  params.set("tolerance", 0.0);
  sim::SceneDescription description;
  const scenes::BimanualReachConfig config = scenes::bimanualConfigFrom(params, description);
  scenes::BimanualReachEnv env(description, config);
  Eigen::VectorXf obs;
  core::StepResult result;
  core::Rng rng(1);
  env.reset(1, obs);
  const int episodes = 100;
  double start = nowSeconds();
  for (int e = 0; e < episodes; ++e) {
    env.reset(std::nullopt, obs);
    for (int t = 0; t < 30; ++t) env.step(env.actionSpace().sample(rng), result);
  }
  double seconds = nowSeconds() - start;
  table.row({"one hand, env only: 30-step episodes / min", format("%.0f", episodes * 60.0 / seconds)});
  table.row({"  physics steps / s inside the env (24 per action, 240 Hz)",
             format("%.0f", episodes * 30.0 * config.actionSubsteps / seconds)});

  // One hand with CACLA acting and learning every step.
  auto batch = core::makeAgentBatchEnv(scene(), params, {}, 1);
  const rl::AlgorithmEntry& entry = app::appCatalog().algorithm("cacla");
  auto learner = entry.create(caclaParams(), batch->behaviour(1), 1);
  batch->reset(1);
  start = nowSeconds();
  const long long steps = 3000;
  for (long long t = 0; t < steps; ++t) {
    learner->act(batch->batch(1).observations, batch->batch(1).actions);
    batch->step();
    rl::TrainingProgress progress;
    progress.steps = t + 1;
    progress.totalSteps = steps;
    learner->observe(batch->batch(1), progress);
    if (learner->wantsUpdate()) learner->update(progress);
  }
  seconds = nowSeconds() - start;
  table.row({"right hand learning (both arms simulated): 30-step episodes / min",
             format("%.0f", steps / 30.0 * 60.0 / seconds)});

  // The scene's world (robot, table, object) stepped through sim::World, beside bare Bullet.
  scenes::BimanualWorld world(description, scenes::WorldMode::Reach);
  const int physicsSteps = 20000;
  start = nowSeconds();
  for (int s = 0; s < physicsSteps; ++s) world.world().step();
  seconds = nowSeconds() - start;
  table.row({"sim::World (scene, reach mode) physics steps / s", format("%.0f", physicsSteps / seconds)});
  table.row({"bare Bullet loop, same robot, physics steps / s",
             format("%.0f", bareBulletStepsPerSecond(world.robot().spec(), world.world().settings(), physicsSteps))});
}

}  // namespace
}  // namespace dojo

int main(int argc, char** argv) {
  using namespace dojo;
  const Options options = parse(argc, argv);
  if (options.greedy) {
    std::printf("## Myopic oracle (right hand)\n\n");
    greedyTable();
    return 0;
  }
  if (options.reachability) {
    std::printf("## Reachability (grid over the joint limits every 2.5 deg)\n\n");
    reachabilityTable();
    return 0;
  }
  std::printf("## Speed\n\n");
  speedTable();
  if (options.skipTrain) return 0;

  std::printf(
      "\n## Training (%lld steps per hand), Table 5.1 (right hand, mean final distance in cm over 10 reaches)\n\n",
      options.stepsPerHand);
  bench::Table table({"seed", "pos 1", "pos 2", "pos 3", "pos 4", "pos 5", "mean", "max", "left mean",
                      "return L/R (last 100)", "success L/R (last 100)", "30-step return L/R (actor)", "train s"});
  std::vector<Trained> runs;
  for (int seed : options.seeds) {
    Trained run = train(seed, options.stepsPerHand);
    const std::vector<double> right = finalDistances(*run.learners[1], scenes::Hand::Right, 10, 100 + seed);
    const std::vector<double> left = finalDistances(*run.learners[0], scenes::Hand::Left, 10, 200 + seed);
    std::vector<std::string> row{std::to_string(seed)};
    for (double d : right) row.push_back(format("%.2f", d));
    const double mean = std::accumulate(right.begin(), right.end(), 0.0) / right.size();
    row.push_back(format("%.2f", mean));
    row.push_back(format("%.2f", *std::max_element(right.begin(), right.end())));
    row.push_back(format("%.2f", std::accumulate(left.begin(), left.end(), 0.0) / left.size()));
    row.push_back(format("%.1f / %.1f", tailMean(run.returns[0], 100), tailMean(run.returns[1], 100)));
    row.push_back(
        format("%.0f %% / %.0f %%", 100 * tailMean(run.successes[0], 100), 100 * tailMean(run.successes[1], 100)));
    row.push_back(format("%.1f / %.1f", fullEpisodeReturn(*run.learners[0], scenes::Hand::Left, 2, 300 + seed),
                         fullEpisodeReturn(*run.learners[1], scenes::Hand::Right, 2, 400 + seed)));
    row.push_back(format("%.0f", run.seconds));
    table.row(row);
    if (options.curve) {
      // The learning curve: mean accumulated reward of each block of 100 episodes, per hand.
      for (int b = 1; b >= 0; --b) {
        std::string line = b == 1 ? "  right, per 100 episodes:" : "  left,  per 100 episodes:";
        const std::vector<double>& r = run.returns[static_cast<std::size_t>(b)];
        for (std::size_t k = 0; k + 100 <= r.size(); k += 100)
          line += format(
              " %.1f",
              std::accumulate(r.begin() + static_cast<long>(k), r.begin() + static_cast<long>(k + 100), 0.0) / 100.0);
        std::printf("%s\n", line.c_str());
      }
    }
    if (options.trace) {
      traceReaches(*runs.emplace_back(std::move(run)).learners[1], scenes::Hand::Right);
      traceReaches(*runs.back().learners[0], scenes::Hand::Left);
      continue;
    }
    runs.push_back(std::move(run));
  }
  if (options.graspTrials > 0) {
    std::printf("\n## Grasp (%d trials per object, object at trained position 5 ± 1 cm)\n\n", options.graspTrials);
    graspTable(*runs.front().learners[0], *runs.front().learners[1], options.graspTrials, options.seeds.front());
  }
  return 0;
}
