// robodojo rollout --scene S [--set key=value]... --seed N (--actions FILE|- | --policy CHECKPOINT)
//
// Prints one JSON line per step: t = 0 is the reset observation (action and reward null), then
// the observation after each step with the action taken and the (unnormalized) reward. With a
// policy the checkpoint's normalizer is applied to what the policy sees, never to what is printed.
// One episode of behaviour 0, agent 0 is played; it ends at termination, truncation, the end of
// the actions or --max-steps.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/env/env_factory.h"
#include "core/env/vec_normalize.h"
#include "core/train/json_text.h"
#include "core/train/restored_run.h"
#include "core/train/run_env.h"

namespace dojo::app {
namespace {

std::string floatList(const Eigen::Ref<const Eigen::VectorXf>& values) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i) out += ",";
    out += std::isfinite(values[i]) ? core::formatFloat(values[i]) : std::string("null");
  }
  return out + "]";
}

// An action as JSON: an integer for Discrete, a list of integers or floats otherwise.
std::string actionJson(const core::Space& space, const Eigen::Ref<const Eigen::VectorXf>& action) {
  if (space.kind == core::Space::Kind::Discrete) return std::to_string(std::lround(action[0]));
  if (space.kind == core::Space::Kind::MultiDiscrete) {
    std::string out = "[";
    for (Eigen::Index i = 0; i < action.size(); ++i) out += (i ? "," : "") + std::to_string(std::lround(action[i]));
    return out + "]";
  }
  return floatList(action);
}

// Reads actions one per line ("1", "[0.5, -0.2]" or "0.5 -0.2"); blank lines and # comments are skipped.
class ActionReader {
 public:
  ActionReader(const std::string& path, const core::Space& space)
      : m_name(path == "-" ? "<stdin>" : path), m_space(space) {
    if (path != "-") {
      // A folder opens as an empty stream on Linux; it is not a list of actions.
      if (std::filesystem::is_directory(path))
        throw core::InputError({path, 0, 0, "--actions"}, "is a folder, not a file");
      m_file.open(path);
      if (!m_file)
        throw core::InputError({path, 0, 0, "--actions"},
                               std::filesystem::exists(path) ? "cannot read file" : "no such file");
    }
    m_action = Eigen::VectorXf::Zero(space.flatSize());
  }

  /// The next action, or nullptr at the end of the input.
  const Eigen::VectorXf* next() {
    std::istream& in = m_file.is_open() ? static_cast<std::istream&>(m_file) : std::cin;
    std::string line;
    while (std::getline(in, line)) {
      ++m_line;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
      parse(line);
      return &m_action;
    }
    return nullptr;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw core::InputError({m_name, m_line, 0, "action"}, message);
  }

  void parse(std::string line) {
    // A bare list of numbers is read as a flow sequence.
    if (line.find('[') == std::string::npos) {
      for (char& c : line)
        if (c == ',' || c == '\t') c = ' ';
      std::string items;
      std::size_t position = 0;
      while ((position = line.find_first_not_of(' ', position)) != std::string::npos) {
        const std::size_t end = line.find(' ', position);
        items += (items.empty() ? "" : ", ") + line.substr(position, end - position);
        position = end;
      }
      line = "[" + items + "]";
    }
    YAML::Node node;
    try {
      node = YAML::Load(line);
    } catch (const YAML::Exception& e) {
      fail("cannot parse '" + line + "': " + e.msg);
    }
    if (!node.IsSequence()) fail("expected numbers such as 1 or [0.5, -0.2]");
    if (static_cast<int>(node.size()) != m_space.flatSize())
      fail("expected " + std::to_string(m_space.flatSize()) + " number(s) for " + m_space.describe() + ", got " +
           std::to_string(node.size()));
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string text = node[i].IsScalar() ? node[i].Scalar() : std::string();
      std::size_t used = 0;
      float value = 0.0f;
      try {
        value = std::stof(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (text.empty() || used != text.size()) fail("element " + std::to_string(i) + " is not a number");
      m_action[static_cast<Eigen::Index>(i)] = value;
    }
    if (!m_space.contains(m_action)) fail("not in the action space " + m_space.describe());
  }

  std::string m_name;
  const core::Space& m_space;
  std::ifstream m_file;
  int m_line = 0;
  Eigen::VectorXf m_action;
};

class RolloutCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand("rollout", "Play one episode and print every step as a JSON line.");
    sub->add_option("--scene", m_scene, "Scene id (required with --actions; must match the policy's scene).");
    sub->add_option("--set", m_sets, "Override a scene or reward parameter: key=value.")
        ->expected(1)
        ->allow_extra_args(false)
        ->take_all();
    sub->add_option("--seed", m_seed, "Seed of the episode.")->required();
    sub->add_option("--actions", m_actions, "File with one action per line, or - for standard input.");
    sub->add_option("--policy", m_policy, "Checkpoint (or run folder) whose deterministic policy acts.");
    sub->add_option("--max-steps", m_maxSteps, "Stop after this many steps at most (default 100000).");
    return sub;
  }

  int run() override {
    // Exactly one action source, a valid seed and step limit.
    if (m_actions.empty() == m_policy.empty())
      throw core::InputError({"", 0, 0, "--actions/--policy"},
                             "give exactly one of --actions FILE and --policy CHECKPOINT");
    const auto seed = static_cast<std::uint64_t>(parseIntegerFlag(m_seed, "--seed", 0, 4611686018427387904LL));
    const long long maxSteps =
        m_maxSteps.empty() ? 100000 : parseIntegerFlag(m_maxSteps, "--max-steps", 1, 1000000000LL);
    std::vector<core::ConfigOverride> overrides;
    for (const auto& text : m_sets) overrides.push_back(core::parseOverride(text, "--set"));

    // The env: the policy's own pipeline (its normalizer frozen), or one plain copy of the scene.
    std::unique_ptr<core::AgentBatchEnv> env;
    core::RestoredRun policy;
    if (!m_policy.empty()) {
      policy = core::restoreRun(appCatalog(), folderArgument(m_policy));
      if (!m_scene.empty() && m_scene != policy.config.sceneId)
        throw core::InputError({"", 0, 0, "--scene"}, "the policy was trained on scene '" + policy.config.sceneId +
                                                          "', not '" + m_scene + "'");
      core::RunConfig config = policy.config;
      for (const auto& o : overrides) core::applyOverride(config, o, {"scene", "reward"});
      env = core::makeRunEnv(appCatalog(), config);
      if (core::VecNormalize* normalizer = core::findNormalizer(*env)) {
        normalizer->setTraining(false);
        if (core::VecNormalize* trained = core::findNormalizer(*policy.env))
          for (int b = 0; b < env->numBehaviours(); ++b) normalizer->setStatistics(b, trained->statistics(b));
      }
    } else {
      if (m_scene.empty()) throw core::InputError({"", 0, 0, "--scene"}, "is required with --actions");
      const core::RunConfig config = core::resolveSceneConfig(appCatalog(), m_scene, {"", 0, 0, "--scene"}, overrides);
      env = core::makeAgentBatchEnv(appCatalog().scene(config.sceneId, {"", 0, 0, "--scene"}), config.scene, {}, 1);
      core::applyRewardWeights(*env, config.reward);
      if (env->numBehaviours() != 1)
        throw core::InputError({"", 0, 0, "--actions"},
                               "scene '" + config.sceneId + "' has several behaviours; use --policy");
    }

    // What is printed comes from the unnormalized batch; what the policy sees from the outer one.
    core::VecNormalize* normalizer = core::findNormalizer(*env);
    const core::AgentBatch& raw = normalizer ? normalizer->inner().batch(0) : env->batch(0);
    const core::Space& actionSpace = env->behaviour(0).actionSpace;
    std::optional<ActionReader> reader;
    if (!m_actions.empty()) reader.emplace(m_actions, actionSpace);

    env->reset(seed);
    printStep(0, raw.observations.col(0), "null", "null", false, false);
    for (long long t = 1; t <= maxSteps; ++t) {
      if (reader) {
        const Eigen::VectorXf* action = reader->next();
        if (!action) break;
        env->batch(0).actions.col(0) = *action;
      } else {
        for (int b = 0; b < env->numBehaviours(); ++b)
          policy.learners[static_cast<std::size_t>(b)]->predict(env->batch(b).observations, env->batch(b).actions);
      }
      const std::string action = actionJson(actionSpace, env->batch(0).actions.col(0));
      env->step();
      const bool terminated = raw.terminated[0] != 0, truncated = raw.truncated[0] != 0;
      const auto observation = terminated || truncated ? raw.finalObservations.col(0) : raw.observations.col(0);
      const float reward = raw.rawRewards[0];
      printStep(t, observation, action, std::isfinite(reward) ? core::formatFloat(reward) : "null", terminated,
                truncated);
      if (terminated || truncated) break;
    }
    std::cout << std::flush;
    return kExitOk;
  }

 private:
  static void printStep(long long t, const Eigen::Ref<const Eigen::VectorXf>& observation, const std::string& action,
                        const std::string& reward, bool terminated, bool truncated) {
    core::JsonObject o;
    o.integer("t", t).raw("obs", floatList(observation)).raw("action", action).raw("reward", reward);
    o.boolean("terminated", terminated).boolean("truncated", truncated);
    std::cout << o.str() << '\n';
  }

  std::string m_scene, m_seed, m_actions, m_policy, m_maxSteps;
  std::vector<std::string> m_sets;
};

}  // namespace

std::unique_ptr<Command> makeRolloutCommand() { return std::make_unique<RolloutCommand>(); }

}  // namespace dojo::app
