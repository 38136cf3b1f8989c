// ML-Agents trainer configs onto RoboDojo's run config.
// References: Unity ML-Agents, docs/Training-Configuration-File.md, mlagents/trainers/settings.py
// (keys and defaults), ppo/optimizer_torch.py (decay floors 1e-10, 0.1, 1e-5; no gradient clipping;
// value loss weight 0.5), torch_entities/layers.py (LinearEncoder, Swish, Kaiming-normal init),
// torch_entities/encoders.py (Normalizer, clipped to ±5); the crawler spec §1.8 and §3.4.
//  1. The file is read with the duplicate-refusing loader; every mapping is checked against the keys
//     ML-Agents knows at that level. A key ML-Agents does not know is an error with "did you mean"
//     (ML-Agents refuses it too). A key it knows that we do not reproduce is an error too, unless
//     the import lists it as ignored; a key with no effect here (vis_encode_type without images)
//     becomes a note row.
//  2. One behaviour is imported: the only one, or the one named by options.behaviour.
//  3. A key the file leaves out takes ML-Agents' default when it changes learning (hyperparameters,
//     network_settings, gamma, strength, max_steps, time_horizon), shown as "(default) value";
//     bookkeeping keys (summary_freq, checkpoints) are mapped only when given.
//  4. buffer_size counts samples of all agents: n_steps = ⌈buffer_size / n_envs⌉ per agent, and
//     batch_size keeps ML-Agents' number of minibatches per epoch, buffer_size / batch_size (20480 /
//     2048 with 25 agents: n_steps 820, batch_size 2050).
//  5. Schedules decay linearly to ML-Agents' floors (lr 1e-10, ε 0.1, β 1e-5); beta_schedule and
//     epsilon_schedule default to learning_rate_schedule when only that is given, else to linear.
//  6. hidden_units × num_layers gives both net_arch_pi and net_arch_vf (separate actor and critic),
//     the layer count by options.layerRule; Swish and ML-Agents' initialization are implied.
//  7. reward_signals.extrinsic: gamma → algorithm.gamma, strength scales every reward weight.
//  8. Values are set through the ParamSets, so our ranges are checked and an error names the
//     ML-Agents file, line and key. The config changes only when everything succeeded.
#include "core/train/mlagents_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/text_match.h"
#include "core/params/yaml_load.h"

namespace dojo::core {

const std::vector<std::pair<std::string, MlAgentsLayerRule>>& mlAgentsLayerRuleNames() {
  static const std::vector<std::pair<std::string, MlAgentsLayerRule>> names = {
      {"at_least_two", MlAgentsLayerRule::AtLeastTwo}, {"exact", MlAgentsLayerRule::Exact}};
  return names;
}

int mlAgentsHiddenLayers(int numLayers, MlAgentsLayerRule rule) {
  return rule == MlAgentsLayerRule::AtLeastTwo ? std::max(numLayers, 2) : numLayers;
}

namespace {

constexpr const char* kImplied = "(ML-Agents PPO)";

// What a key ML-Agents knows becomes here.
enum class KeyUse { Mapped, NoEffect, Unsupported };

struct KnownKey {
  const char* key;
  KeyUse use;
  const char* reason;  // for NoEffect and Unsupported
};

const std::vector<KnownKey> kTopKeys = {
    {"behaviors", KeyUse::Mapped, ""},
    {"env_settings", KeyUse::Mapped, ""},
    {"engine_settings", KeyUse::Unsupported,
     "Unity engine settings (time scale, quality); scenes set their own physics"},
    {"checkpoint_settings", KeyUse::Unsupported, "run ids and resume flags; use --out and --resume"},
    {"torch_settings", KeyUse::Unsupported, "PyTorch device; training runs on the CPU"},
    {"environment_parameters", KeyUse::Unsupported, "curricula and samplers are not reproduced; use --set scene keys"},
    {"default_settings", KeyUse::Unsupported, "settings shared by behaviours; write them into the behaviour"},
    {"debug", KeyUse::Unsupported, "ML-Agents' debug logging"},
};

const std::vector<KnownKey> kEnvKeys = {
    {"seed", KeyUse::Mapped, ""},
    {"env_path", KeyUse::Unsupported, "the scene is chosen with --scene"},
    {"env_args", KeyUse::Unsupported, "arguments of a Unity executable"},
    {"base_port", KeyUse::Unsupported, "Unity's communication port"},
    {"num_envs", KeyUse::Unsupported, "Unity instances; set trainer.n_envs (--set n_envs=N) for the agents"},
    {"num_areas", KeyUse::Unsupported, "training areas of a Unity scene; set trainer.n_envs (--set n_envs=N)"},
    {"timeout_wait", KeyUse::Unsupported, "Unity's start-up timeout"},
    {"max_lifetime_restarts", KeyUse::Unsupported, "restarts of a crashed Unity executable"},
    {"restarts_rate_limit_n", KeyUse::Unsupported, "restarts of a crashed Unity executable"},
    {"restarts_rate_limit_period_s", KeyUse::Unsupported, "restarts of a crashed Unity executable"},
};

const std::vector<KnownKey> kBehaviourKeys = {
    {"trainer_type", KeyUse::Mapped, ""},
    {"hyperparameters", KeyUse::Mapped, ""},
    {"network_settings", KeyUse::Mapped, ""},
    {"reward_signals", KeyUse::Mapped, ""},
    {"max_steps", KeyUse::Mapped, ""},
    {"time_horizon", KeyUse::Mapped, ""},
    {"summary_freq", KeyUse::Mapped, ""},
    {"keep_checkpoints", KeyUse::Mapped, ""},
    {"checkpoint_interval", KeyUse::Mapped, ""},
    {"threaded", KeyUse::NoEffect, "ML-Agents' update thread; here the session's worker thread trains"},
    {"init_path", KeyUse::Unsupported, "initializing from an ML-Agents checkpoint"},
    {"even_checkpoints", KeyUse::Unsupported, "evenly spaced checkpoints; use checkpoint_interval"},
    {"self_play", KeyUse::Unsupported, "self-play is not implemented"},
    {"behavioral_cloning", KeyUse::Unsupported, "behavioural cloning from demonstrations is not implemented"},
};

const std::vector<KnownKey> kHyperparameterKeys = {
    {"batch_size", KeyUse::Mapped, ""},    {"buffer_size", KeyUse::Mapped, ""},
    {"learning_rate", KeyUse::Mapped, ""}, {"learning_rate_schedule", KeyUse::Mapped, ""},
    {"beta", KeyUse::Mapped, ""},          {"epsilon", KeyUse::Mapped, ""},
    {"lambd", KeyUse::Mapped, ""},         {"num_epoch", KeyUse::Mapped, ""},
    {"beta_schedule", KeyUse::Mapped, ""}, {"epsilon_schedule", KeyUse::Mapped, ""},
    {"shared_critic", KeyUse::Mapped, ""},
};

const std::vector<KnownKey> kNetworkKeys = {
    {"normalize", KeyUse::Mapped, ""},
    {"hidden_units", KeyUse::Mapped, ""},
    {"num_layers", KeyUse::Mapped, ""},
    {"vis_encode_type", KeyUse::NoEffect, "visual encoders only; observations here are vectors"},
    {"goal_conditioning_type", KeyUse::NoEffect, "goal observations only; observations here are one vector"},
    {"memory", KeyUse::Unsupported, "recurrent (LSTM) policies are not implemented"},
};

const std::vector<KnownKey> kRewardSignalKeys = {
    {"extrinsic", KeyUse::Mapped, ""},
    {"curiosity", KeyUse::Unsupported, "the curiosity reward is not implemented"},
    {"gail", KeyUse::Unsupported, "GAIL is not implemented"},
    {"rnd", KeyUse::Unsupported, "random network distillation is not implemented"},
};

const std::vector<KnownKey> kExtrinsicKeys = {
    {"gamma", KeyUse::Mapped, ""},
    {"strength", KeyUse::Mapped, ""},
    {"network_settings", KeyUse::NoEffect, "the extrinsic reward has no network"},
};

InputLocation locate(const YAML::Node& node, const std::string& file, const std::string& key) {
  InputLocation where{file, 0, 0, key};
  if (node.IsDefined() && node.Mark().line >= 0) {
    where.line = node.Mark().line + 1;
    where.column = node.Mark().column + 1;
  }
  return where;
}

bool present(const YAML::Node& node) { return node.IsDefined() && !node.IsNull(); }

std::string formatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string intList(int width, int count) {
  std::string out = "[";
  for (int i = 0; i < count; ++i) out += (i ? ", " : "") + std::to_string(width);
  return out + "]";
}

// The text of a value for the table: scalars as written, anything else as flow YAML.
std::string valueText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// One key of an ML-Agents mapping: its node (possibly undefined), location and relative name.
struct Field {
  YAML::Node node;
  InputLocation where;
  std::string relative;  // key path below the behaviour, as the table shows it
  bool given = false;
};

// The import of one file into a working copy of the run config.
class Importer {
 public:
  Importer(RunConfig& config, std::string file, const MlAgentsImportOptions& options)
      : m_config(config), m_file(std::move(file)), m_options(options) {
    m_result.file = m_file;
  }

  MlAgentsImport run(const std::string& text);

 private:
  // Structure: known keys only; unsupported ones refused or listed; no-effect ones noted.
  void checkKeys(const YAML::Node& mapping, const std::string& path, const std::string& relative,
                 const std::vector<KnownKey>& known);
  void unsupported(const InputLocation& where, const std::string& reason);
  Field field(const YAML::Node& parent, const std::string& path, const std::string& relative, const char* key) const;
  const YAML::Node& mappingOrEmpty(const YAML::Node& node, const InputLocation& where) const;

  // Typed values with ML-Agents' default when the key is left out.
  double number(const Field& f, double fallback) const;
  long long integer(const Field& f, long long fallback, long long minimum) const;
  bool boolean(const Field& f, bool fallback) const;
  std::string schedule(const Field& f, const std::string& fallback) const;
  std::string shown(const Field& f, const std::string& value) const {
    return f.given ? valueText(f.node) : "(default) " + value;
  }

  // Sets one of our keys and records the row.
  void set(const std::string& ourKey, const std::string& ourValue, const std::string& mlKey, const std::string& mlValue,
           const std::string& note, const InputLocation& where);
  void note(const std::string& mlKey, const std::string& mlValue, const std::string& note, const InputLocation& where,
            const std::string& ourKey = "", const std::string& ourValue = "");

  void chooseBehaviour(const YAML::Node& behaviours, const InputLocation& where, YAML::Node& chosen);
  void importEnvSettings(const YAML::Node& env);
  void importBehaviour(const YAML::Node& behaviour, const std::string& path);
  void importHyperparameters(const YAML::Node& behaviour, const std::string& path);
  void importNetwork(const YAML::Node& behaviour, const std::string& path);
  void importRewardSignals(const YAML::Node& behaviour, const std::string& path);
  void importTrainerKeys(const YAML::Node& behaviour, const std::string& path);
  void addImplied();

  RunConfig& m_config;
  std::string m_file;
  MlAgentsImportOptions m_options;
  MlAgentsImport m_result;
  int m_nSteps = 1;
};

void Importer::unsupported(const InputLocation& where, const std::string& reason) {
  if (!m_options.ignoreUnsupported)
    throw InputError(where, "not supported: " + reason + " (pass --mlagents-ignore-unsupported to list it as ignored)");
  m_result.ignored.push_back({where, reason});
}

void Importer::checkKeys(const YAML::Node& mapping, const std::string& path, const std::string& relative,
                         const std::vector<KnownKey>& known) {
  if (!mapping.IsMap()) throw InputError(locate(mapping, m_file, path), "expected a mapping");
  std::vector<std::string> names;
  names.reserve(known.size());
  for (const auto& k : known) names.emplace_back(k.key);
  for (const auto& item : mapping) {
    const std::string key = item.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    const InputLocation where = locate(item.first, m_file, full);
    const auto found = std::find_if(known.begin(), known.end(), [&](const KnownKey& k) { return key == k.key; });
    if (found == known.end())
      throw InputError(
          where, "unknown ML-Agents key" + didYouMean(key, names) + "; expected one of: " + [&] {
            std::string all;
            for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
            return all;
          }());
    if (found->use == KeyUse::Unsupported) unsupported(where, found->reason);
    if (found->use == KeyUse::NoEffect)
      note(relative.empty() ? key : relative + "." + key, valueText(item.second),
           std::string("no effect: ") + found->reason, where);
  }
}

Field Importer::field(const YAML::Node& parent, const std::string& path, const std::string& relative,
                      const char* key) const {
  Field f;
  f.relative = relative.empty() ? key : relative + "." + key;
  const std::string full = path.empty() ? std::string(key) : path + "." + key;
  f.where = {m_file, 0, 0, full};
  if (!present(parent)) return f;
  // Locate the key itself (not its value) so the message points at the line that names it.
  for (const auto& item : parent)
    if (item.first.Scalar() == key) {
      f.node = item.second;
      f.where = locate(item.first, m_file, full);
      f.given = present(item.second);
    }
  return f;
}

double Importer::number(const Field& f, double fallback) const {
  if (!f.given) return fallback;
  try {
    if (f.node.IsScalar()) return f.node.as<double>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(f.where, "expected a number, got '" + valueText(f.node) + "'");
}

long long Importer::integer(const Field& f, long long fallback, long long minimum) const {
  if (!f.given) return fallback;
  // ML-Agents accepts integral floats such as 1.0e7 for integer keys.
  const double value = number(f, 0.0);
  if (value != std::floor(value) || std::abs(value) > 1e15)
    throw InputError(f.where, "expected an integer, got '" + valueText(f.node) + "'");
  if (value < static_cast<double>(minimum))
    throw InputError(f.where, "must be at least " + std::to_string(minimum) + ", got " + valueText(f.node));
  return static_cast<long long>(value);
}

bool Importer::boolean(const Field& f, bool fallback) const {
  if (!f.given) return fallback;
  try {
    if (f.node.IsScalar()) return f.node.as<bool>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(f.where, "expected true or false, got '" + valueText(f.node) + "'");
}

std::string Importer::schedule(const Field& f, const std::string& fallback) const {
  if (!f.given) return fallback;
  std::string value = f.node.IsScalar() ? f.node.Scalar() : valueText(f.node);
  if (value != "linear" && value != "constant")
    throw InputError(f.where, "unknown schedule '" + value + "'" + didYouMean(value, {"linear", "constant"}) +
                                  "; expected linear or constant");
  return value;
}

void Importer::set(const std::string& ourKey, const std::string& ourValue, const std::string& mlKey,
                   const std::string& mlValue, const std::string& note, const InputLocation& where) {
  // Our key is qualified: "<section>.<key>"; the ParamSet validates type and range at the ML-Agents line.
  const auto dot = ourKey.find('.');
  m_config.section(ourKey.substr(0, dot)).setFromText(ourKey.substr(dot + 1), ourValue, where);
  m_result.rows.push_back({mlKey, mlValue, ourKey, ourValue, note, where});
}

void Importer::note(const std::string& mlKey, const std::string& mlValue, const std::string& text,
                    const InputLocation& where, const std::string& ourKey, const std::string& ourValue) {
  m_result.rows.push_back({mlKey, mlValue, ourKey, ourValue, text, where});
}

void Importer::chooseBehaviour(const YAML::Node& behaviours, const InputLocation& where, YAML::Node& chosen) {
  if (!behaviours.IsMap() || behaviours.size() == 0)
    throw InputError(where, "expected a mapping of behaviour names to trainer settings");
  std::vector<std::string> names;
  for (const auto& item : behaviours) names.push_back(item.first.Scalar());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (m_options.behaviour.empty()) {
    if (names.size() > 1) throw InputError(where, "several behaviours (" + list + "): pick one with --behavior NAME");
    m_result.behaviourName = names.front();
  } else {
    if (std::find(names.begin(), names.end(), m_options.behaviour) == names.end())
      throw InputError({"", 0, 0, "--behavior"}, "no behaviour '" + m_options.behaviour + "' in " + m_file +
                                                     didYouMean(m_options.behaviour, names) + "; it has: " + list);
    m_result.behaviourName = m_options.behaviour;
  }
  chosen = behaviours[m_result.behaviourName];
}

void Importer::importEnvSettings(const YAML::Node& env) {
  checkKeys(env, "env_settings", "env_settings", kEnvKeys);
  const Field seed = field(env, "env_settings", "env_settings", "seed");
  if (!seed.given) return;
  const long long value = integer(seed, -1, -1);
  if (value < 0)
    note(seed.relative, valueText(seed.node), "ML-Agents draws a random seed; trainer.seed keeps its value",
         seed.where);
  else
    set("trainer.seed", std::to_string(value), seed.relative, valueText(seed.node), "", seed.where);
}

void Importer::importHyperparameters(const YAML::Node& behaviour, const std::string& path) {
  const Field group = field(behaviour, path, "", "hyperparameters");
  const std::string at = path + ".hyperparameters";
  if (group.given) checkKeys(group.node, at, "hyperparameters", kHyperparameterKeys);
  auto key = [&](const char* name) { return field(group.node, at, "hyperparameters", name); };

  // Rollout and minibatches: buffer_size counts the samples of all agents (detail 4).
  const Field buffer = key("buffer_size"), batch = key("batch_size");
  const long long bufferSize = integer(buffer, 10240, 1), batchSize = integer(batch, 1024, 1);
  const long long nEnvs = m_config.trainerConfig().nEnvs;
  const long long nSteps = (bufferSize + nEnvs - 1) / nEnvs;
  const long long rollout = nSteps * nEnvs;
  const long long minibatches = std::max(1LL, bufferSize / batchSize);
  const long long ourBatch = (rollout + minibatches - 1) / minibatches;
  m_nSteps = static_cast<int>(std::min<long long>(nSteps, 1000000000LL));
  set("algorithm.n_steps", std::to_string(nSteps), buffer.relative, shown(buffer, "10240"),
      "per agent: ceil(" + std::to_string(bufferSize) + " / n_envs " + std::to_string(nEnvs) + "), a rollout of " +
          std::to_string(rollout) + " samples",
      buffer.where);
  set("algorithm.batch_size", std::to_string(ourBatch), batch.relative, shown(batch, "1024"),
      "keeps ML-Agents' " + std::to_string(minibatches) + " minibatches per epoch (buffer_size / batch_size)",
      batch.where);

  // Learning rate and its schedule, decaying to ML-Agents' floor (detail 5).
  const Field lr = key("learning_rate"), lrSchedule = key("learning_rate_schedule");
  set("algorithm.learning_rate", formatNumber(number(lr, 3e-4)), lr.relative, shown(lr, "0.0003"), "", lr.where);
  const std::string lrKind = schedule(lrSchedule, "linear");
  set("algorithm.lr_schedule", lrKind, lrSchedule.relative, shown(lrSchedule, "linear"), "", lrSchedule.where);
  set("algorithm.lr_floor", "1e-10", lrSchedule.relative, shown(lrSchedule, "linear"),
      "ML-Agents' learning-rate decay floor", lrSchedule.where);

  // β and ε, with schedules that follow learning_rate_schedule when only that is given.
  const std::string followed = lrSchedule.given ? lrKind : "linear";
  const Field beta = key("beta"), betaSchedule = key("beta_schedule");
  set("algorithm.ent_coef", formatNumber(number(beta, 5e-3)), beta.relative, shown(beta, "0.005"), "", beta.where);
  const std::string betaKind = schedule(betaSchedule, followed);
  set("algorithm.ent_coef_schedule", betaKind, betaSchedule.relative, shown(betaSchedule, followed),
      betaSchedule.given ? "" : "follows learning_rate_schedule", betaSchedule.where);
  set("algorithm.ent_coef_floor", "1e-05", betaSchedule.relative, shown(betaSchedule, followed),
      "ML-Agents' beta decay floor", betaSchedule.where);
  const Field epsilon = key("epsilon"), epsilonSchedule = key("epsilon_schedule");
  set("algorithm.clip_range", formatNumber(number(epsilon, 0.2)), epsilon.relative, shown(epsilon, "0.2"),
      "ML-Agents also clips the value change by epsilon (not reproduced: clip_range_vf 0)", epsilon.where);
  const std::string epsilonKind = schedule(epsilonSchedule, followed);
  set("algorithm.clip_range_schedule", epsilonKind, epsilonSchedule.relative, shown(epsilonSchedule, followed),
      epsilonSchedule.given ? "" : "follows learning_rate_schedule", epsilonSchedule.where);
  set("algorithm.clip_range_floor", "0.1", epsilonSchedule.relative, shown(epsilonSchedule, followed),
      "ML-Agents' epsilon decay floor", epsilonSchedule.where);

  // λ, epochs, and the critic (separate here, as ML-Agents' default).
  const Field lambd = key("lambd"), epochs = key("num_epoch"), shared = key("shared_critic");
  set("algorithm.gae_lambda", formatNumber(number(lambd, 0.95)), lambd.relative, shown(lambd, "0.95"), "", lambd.where);
  set("algorithm.n_epochs", std::to_string(integer(epochs, 3, 1)), epochs.relative, shown(epochs, "3"), "",
      epochs.where);
  if (boolean(shared, false))
    unsupported(shared.where, "a critic sharing the actor's body; actor and critic are separate networks here");
  else if (shared.given)
    note(shared.relative, valueText(shared.node), "separate actor and critic: net_arch_pi and net_arch_vf",
         shared.where);
}

void Importer::importNetwork(const YAML::Node& behaviour, const std::string& path) {
  const Field group = field(behaviour, path, "", "network_settings");
  const std::string at = path + ".network_settings";
  if (group.given) checkKeys(group.node, at, "network_settings", kNetworkKeys);
  auto key = [&](const char* name) { return field(group.node, at, "network_settings", name); };

  // Observation normalization: a running mean and variance, clipped to ±5 as ML-Agents' Normalizer.
  const Field normalize = key("normalize");
  const bool on = boolean(normalize, false);
  set("trainer.normalize_observation", on ? "true" : "false", normalize.relative, shown(normalize, "false"),
      on ? "running mean and variance of every observation (SB3 VecNormalize statistics)" : "", normalize.where);
  if (on)
    set("trainer.clip_obs", "5", normalize.relative, valueText(normalize.node),
        "ML-Agents clips normalized observations to +-5", normalize.where);

  // Width and depth of both networks (detail 6).
  const Field units = key("hidden_units"), layers = key("num_layers");
  const long long width = integer(units, 128, 1);
  const long long depth = integer(layers, 2, 1);
  if (width > 4096) throw InputError(units.where, "must be at most 4096, got " + std::to_string(width));
  if (depth > 64) throw InputError(layers.where, "must be at most 64, got " + std::to_string(depth));
  const int hidden = mlAgentsHiddenLayers(static_cast<int>(depth), m_options.layerRule);
  note(units.relative, shown(units, "128"), "width of every hidden layer of net_arch_pi and net_arch_vf", units.where);
  const std::string arch = intList(static_cast<int>(width), hidden);
  const std::string rule = m_options.layerRule == MlAgentsLayerRule::AtLeastTwo
                               ? "LinearEncoder builds max(num_layers, 2) = " + std::to_string(hidden) + " layers"
                               : "LinearEncoder builds num_layers = " + std::to_string(hidden) + " layers (exact)";
  set("algorithm.net_arch_pi", arch, layers.relative, shown(layers, "2"), "actor: " + rule, layers.where);
  set("algorithm.net_arch_vf", arch, layers.relative, shown(layers, "2"), "critic: the same, separate", layers.where);
}

void Importer::importRewardSignals(const YAML::Node& behaviour, const std::string& path) {
  const Field group = field(behaviour, path, "", "reward_signals");
  const std::string at = path + ".reward_signals";
  if (group.given) checkKeys(group.node, at, "reward_signals", kRewardSignalKeys);
  const Field extrinsic = field(group.node, at, "reward_signals", "extrinsic");
  if (group.given && !extrinsic.given)
    throw InputError(group.where, "no extrinsic reward signal: RoboDojo always trains on the scene's reward");
  const std::string extrinsicAt = at + ".extrinsic";
  if (extrinsic.given) checkKeys(extrinsic.node, extrinsicAt, extrinsic.relative, kExtrinsicKeys);

  // γ of the extrinsic reward is PPO's discount.
  const Field gamma = field(extrinsic.node, extrinsicAt, extrinsic.relative, "gamma");
  set("algorithm.gamma", formatNumber(number(gamma, 0.99)), gamma.relative, shown(gamma, "0.99"), "", gamma.where);

  // strength multiplies the extrinsic reward: every reward weight of the scene.
  const Field strength = field(extrinsic.node, extrinsicAt, extrinsic.relative, "strength");
  const double factor = number(strength, 1.0);
  if (m_config.reward.keys().empty())
    note(strength.relative, shown(strength, "1.0"), "the scene has no reward terms to scale", strength.where);
  for (const auto& term : m_config.reward.keys())
    set("reward." + term, formatNumber(m_config.reward.number(term) * factor), strength.relative,
        shown(strength, "1.0"), "weight x strength", strength.where);
}

void Importer::importTrainerKeys(const YAML::Node& behaviour, const std::string& path) {
  // max_steps counts decisions of all agents, as trainer.steps does.
  const Field maxSteps = field(behaviour, path, "", "max_steps");
  set("trainer.steps", std::to_string(integer(maxSteps, 500000, 1)), maxSteps.relative, shown(maxSteps, "500000"),
      "env steps of all agents; schedules decay over it", maxSteps.where);

  // time_horizon: no separate cut here; GAE bootstraps at the rollout end and at truncation.
  const Field horizon = field(behaviour, path, "", "time_horizon");
  const long long horizonSteps = integer(horizon, 64, 1);
  note(horizon.relative, shown(horizon, "64"),
       "trajectories are not cut every " + std::to_string(horizonSteps) +
           " steps: GAE bootstraps with V at each rollout end (n_steps " + std::to_string(m_nSteps) +
           ") and at time-limit truncation",
       horizon.where);

  // Bookkeeping, only when given.
  const Field summary = field(behaviour, path, "", "summary_freq");
  if (summary.given)
    set("trainer.log_every", std::to_string(integer(summary, 0, 1)), summary.relative, valueText(summary.node),
        "progress report interval in steps; train.csv gets a line per update", summary.where);
  const Field keep = field(behaviour, path, "", "keep_checkpoints");
  if (keep.given)
    set("trainer.keep_checkpoints", std::to_string(integer(keep, 0, 1)), keep.relative, valueText(keep.node), "",
        keep.where);
  const Field interval = field(behaviour, path, "", "checkpoint_interval");
  if (interval.given)
    set("trainer.checkpoint_every", std::to_string(integer(interval, 0, 1)), interval.relative,
        valueText(interval.node), "", interval.where);
}

void Importer::addImplied() {
  // What ML-Agents' PPO does without a key (detail 6 and the optimizer's constants).
  const InputLocation where{m_file, 0, 0, kImplied};
  set("algorithm.activation_fn", "swish", kImplied, "Swish", "LinearEncoder's activation, x * sigmoid(x)", where);
  set("algorithm.mlagents_init", "true", kImplied, "KaimingHeNormal",
      "hidden N(0, 1/fan_in), policy head x 0.2, Xavier-uniform value head, zero biases", where);
  set("algorithm.log_std_init", "0", kImplied, "log_sigma 0", "state-independent log sigma starting at 0", where);
  set("algorithm.vf_coef", "0.5", kImplied, "0.5", "value loss weight", where);
  set("algorithm.max_grad_norm", "0", kImplied, "none", "ML-Agents does not clip gradients", where);
  set("algorithm.target_kl", "0", kImplied, "none", "no early stop", where);
  set("algorithm.clip_range_vf", "0", kImplied, "epsilon", "value clipping (max form) not reproduced", where);
}

void Importer::importBehaviour(const YAML::Node& behaviour, const std::string& path) {
  checkKeys(behaviour, path, "", kBehaviourKeys);

  // PPO only.
  const Field type = field(behaviour, path, "", "trainer_type");
  const std::string trainer = type.given ? valueText(type.node) : "ppo";
  if (trainer != "ppo")
    throw InputError(type.where, "trainer_type '" + trainer + "' is not supported: only ppo maps onto RoboDojo");
  note(type.relative, shown(type, "ppo"), "", type.where, "algorithm.id", "ppo");

  importHyperparameters(behaviour, path);
  importNetwork(behaviour, path);
  importRewardSignals(behaviour, path);
  importTrainerKeys(behaviour, path);
}

MlAgentsImport Importer::run(const std::string& text) {
  // The YAML itself, duplicates refused.
  YAML::Node root;
  try {
    root = loadYamlText(text, m_file);
  } catch (const YAML::Exception& e) {
    InputLocation where{m_file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0, ""};
    throw InputError(where, "invalid YAML: " + e.msg);
  }
  if (!present(root) || !root.IsMap())
    throw InputError({m_file, 0, 0, "behaviors"}, "expected an ML-Agents trainer config with a behaviors section");
  if (m_config.algorithmId != "ppo")
    throw InputError({m_file, 0, 0, "trainer_type"},
                     "an ML-Agents config maps onto ppo, not '" + m_config.algorithmId + "'");
  checkKeys(root, "", "", kTopKeys);

  // The behaviour: the only one or the one asked for.
  const Field behaviours = field(root, "", "", "behaviors");
  if (!behaviours.given) throw InputError({m_file, 0, 0, "behaviors"}, "no behaviors section");
  YAML::Node chosen;
  chooseBehaviour(behaviours.node, behaviours.where, chosen);
  const std::string path = "behaviors." + m_result.behaviourName;
  std::string quoted = "'";
  for (char c : m_result.behaviourName) quoted += c == '\'' ? "''" : std::string(1, c);
  set("trainer.behaviour_name", quoted + "'", path, "", "the behaviour's name in logs and plots",
      locate(chosen, m_file, path));

  importBehaviour(chosen, path);
  if (const Field env = field(root, "", "", "env_settings"); env.given) importEnvSettings(env.node);
  addImplied();
  return m_result;
}

}  // namespace

MlAgentsImport applyMlAgentsText(RunConfig& config, const std::string& text, const std::string& file,
                                 const MlAgentsImportOptions& options) {
  // Work on a copy so a failed import leaves the config as it was.
  RunConfig working = config;
  Importer importer(working, file, options);
  MlAgentsImport result = importer.run(text);
  config = std::move(working);
  return result;
}

MlAgentsImport applyMlAgentsFile(RunConfig& config, const std::filesystem::path& file,
                                 const MlAgentsImportOptions& options) {
  std::string text;
  try {
    text = readWholeFile(file);
  } catch (const std::exception&) {
    throw InputError({file.string(), 0, 0, "--mlagents-config"},
                     std::filesystem::exists(file) ? "cannot read file" : "no such file");
  }
  return applyMlAgentsText(config, text, file.string(), options);
}

RunConfig resolveMlAgentsRunConfig(const Catalog& catalog, RunConfigSources sources,
                                   const std::filesystem::path& mlagentsFile, const MlAgentsImportOptions& options,
                                   MlAgentsImport& import) {
  // PPO is the only trainer an ML-Agents config maps onto.
  if (!sources.algorithmId.empty() && sources.algorithmId != "ppo")
    throw InputError({"", 0, 0, "--algo"}, "--mlagents-config maps onto ppo, not '" + sources.algorithmId + "'");
  sources.algorithmId = "ppo";

  // Defaults, preset, file and overrides first (n_envs is known then), the mapping, then the overrides again.
  RunConfig config = resolveRunConfig(catalog, sources);
  import = applyMlAgentsFile(config, mlagentsFile, options);
  for (const auto& o : sources.overrides) applyOverride(config, o);
  return config;
}

std::string formatMlAgentsMapping(const MlAgentsImport& import) {
  // Column widths from the rows.
  const std::vector<std::string> header = {"ML-Agents key", "value", "our key", "value", "note"};
  std::vector<std::vector<std::string>> lines = {header};
  for (const auto& row : import.rows)
    lines.push_back({row.mlagentsKey, row.mlagentsValue, row.ourKey.empty() ? "-" : row.ourKey,
                     row.ourKey.empty() && row.ourValue.empty() ? "-" : row.ourValue, row.note});
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& line : lines)
    for (std::size_t c = 0; c < line.size(); ++c) widths[c] = std::max(widths[c], line[c].size());

  // One line per row: key = value -> key = value, then the note.
  std::ostringstream out;
  out << "ML-Agents config " << import.file << ", behaviour " << import.behaviourName << ":\n";
  for (const auto& line : lines) {
    std::string text = "  ";
    for (std::size_t c = 0; c < line.size(); ++c) {
      std::string cell = line[c];
      if (c + 1 < line.size()) cell.resize(widths[c], ' ');
      text += cell;
      if (c == 0 || c == 2) text += " = ";
      if (c == 1) text += " -> ";
      if (c == 3) text += "  ";
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << "\n";
  }
  for (const auto& ignored : import.ignored)
    out << "  ignored: " << InputError::format(ignored.where, ignored.reason) << "\n";
  return out.str();
}

}  // namespace dojo::core
