// robodojo train [CONFIG.yaml] [--scene S] [--algo A] [--set key=value]... [--steps N] [--seed N]
//                [--out DIR] [--resume DIR]
//                [--mlagents-config F [--behavior NAME] [--mlagents-ignore-unsupported] [--mlagents-num-layers R]]
#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <ctime>
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "app/cli/progress_printer.h"
#include "core/train/mlagents_config.h"
#include "core/train/session.h"

namespace dojo::app {
namespace {

// The signal that asked training to stop (0: none); set by the handler, read by the main thread.
std::atomic<int> g_stopSignal{0};

void onStopSignal(int signal) { g_stopSignal.store(signal); }

// SIGINT and SIGTERM: the first one asks for a clean stop, a second one kills as usual.
void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// Blocks (or unblocks) the stop signals in the calling thread; threads started meanwhile inherit it.
void blockStopSignals(bool block) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(block ? SIG_BLOCK : SIG_UNBLOCK, &set, nullptr);
}

// runs/<scene>_<algo>_<yyyymmdd-hhmmss>, with a -2, -3, ... suffix if that exists already.
std::filesystem::path defaultRunFolder(const core::RunConfig& config) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::filesystem::path base =
      std::filesystem::path("runs") / (config.sceneId + "_" + config.algorithmId + "_" + stamp);
  std::filesystem::path candidate = base;
  for (int n = 2; std::filesystem::exists(candidate); ++n) candidate = base.string() + "-" + std::to_string(n);
  return candidate;
}

class TrainCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand("train", "Train a scene with an algorithm, writing a run folder.");
    sub->add_option("config", m_configFile, "Run config YAML (sections scene, algorithm, reward, trainer).");
    sub->add_option("--scene", m_scene, "Scene id (see robodojo list scenes); overrides the file's scene.id.");
    sub->add_option("--algo", m_algorithm, "Algorithm id (see robodojo list algos); default: the scene's preset.");
    sub->add_option(
           "--set", m_sets,
           "Override one parameter: key=value, key qualified (algorithm.learning_rate) or bare when unambiguous.")
        ->expected(1)
        ->allow_extra_args(false)
        ->take_all();
    sub->add_option("--scene-file", m_sceneFile, "Scene file (YAML) for scenes built from one (scene.scene_file).");
    sub->add_option("--steps", m_steps, "Total env steps (trainer.steps).");
    sub->add_option("--seed", m_seed, "Master seed (trainer.seed).");
    sub->add_option("--out", m_out,
                    "Run folder to create (default runs/<scene>_<algo>_<date-time>); must be new or empty.");
    sub->add_option("--resume", m_resume, "Continue the run in this folder from its newest valid checkpoint.");
    sub->add_option("--mlagents-config", m_mlagentsConfig,
                    "ML-Agents trainer config (behaviors: ...) mapped onto ppo; prints the mapping. --set applies "
                    "after it.");
    sub->add_option("--behavior", m_behaviour,
                    "The behaviour of the ML-Agents config to import (when it has several).");
    sub->add_flag("--mlagents-ignore-unsupported", m_ignoreUnsupported,
                  "List ML-Agents keys that are not reproduced as ignored instead of refusing them.");
    sub->add_option("--mlagents-num-layers", m_numLayersRule,
                    "num_layers semantics: at_least_two (newer LinearEncoder, 1 -> 2 layers; default) or exact.");
    return sub;
  }

  int run() override {
    std::unique_ptr<core::Session> session = m_resume.empty() ? startNewRun() : resumeRun();
    const std::string runDir = session->runDirectory().root().string();
    std::cout << (m_resume.empty() ? "training " : "resuming ") << session->initialConfig().sceneId << " with "
              << session->initialConfig().algorithmId << " in " << runDir << std::endl;
    if (const auto stale = session->staleLockTakenOver())
      std::cout << "took over the stale run.lock of " << stale->describe() << " (that process is gone)" << std::endl;

    // The worker must not take the stop signals: block them while it starts, then take them here.
    const bool terminal = stdoutIsTerminal();
    ProgressPrinter printer(std::cout, terminal);
    session->addCallback(&printer);
    g_stopSignal.store(0);
    installStopHandlers();
    blockStopSignals(true);
    session->start();
    blockStopSignals(false);

    // Wait, redrawing the bar on a terminal and passing a stop signal on as a clean stop.
    bool stopSent = false;
    while (!session->waitFor(std::chrono::milliseconds(terminal ? 200 : 100))) {
      // A stop signal, or the divergence guard's pause (headless, nobody can fork): a clean stop.
      if ((g_stopSignal.load() != 0 || session->state().diverged) && !stopSent) {
        session->stop();
        stopSent = true;
      }
      printer.draw(session->state());
    }
    const core::SessionState state = session->state();
    int stepsPerEnvStep = 0;
    for (const core::BehaviourInfo& behaviour : session->behaviours()) stepsPerEnvStep += behaviour.numAgents;
    printer.printFinal(state, runDir, stepsPerEnvStep);
    if (state.diverged) {
      std::cerr << "robodojo train: training diverged: " << oneLine(state.divergenceMessage)
                << (state.lastGoodCheckpoint.empty() ? "; start again with other parameters"
                                                     : "; continue from it with robodojo train --resume " + runDir +
                                                           " (or fork it with other parameters in the studio)")
                << std::endl;
      return kExitInternal;
    }
    if (state.status == core::RunStatus::Failed) {
      std::cerr << "robodojo train: training failed: " << oneLine(state.error) << std::endl;
      return kExitInternal;
    }
    // 128 + signal when a signal cut the run short (a signal after the last step changes nothing).
    if (const int signal = g_stopSignal.load(); signal != 0 && state.status == core::RunStatus::Interrupted)
      return 128 + signal;
    return kExitOk;
  }

 private:
  // Overrides from --set, --steps and --seed, in that order (so the dedicated flags win).
  std::vector<core::ConfigOverride> overrides(bool withSets) const {
    std::vector<core::ConfigOverride> out;
    if (withSets)
      for (const auto& text : m_sets) out.push_back(core::parseOverride(text, "--set"));
    // The scene file as an absolute path, so the run's config.yaml reproduces it from anywhere.
    if (!m_sceneFile.empty()) {
      std::string quoted = "'";
      for (char c : std::filesystem::absolute(m_sceneFile).lexically_normal().string())
        quoted += c == '\'' ? "''" : std::string(1, c);
      out.push_back({"scene.scene_file", quoted + "'", "--scene-file"});
    }
    if (!m_steps.empty())
      out.push_back(
          {"trainer.steps", std::to_string(parseIntegerFlag(m_steps, "--steps", 1, 1000000000000LL)), "--steps"});
    if (!m_seed.empty())
      out.push_back(
          {"trainer.seed", std::to_string(parseIntegerFlag(m_seed, "--seed", 0, 4611686018427387904LL)), "--seed"});
    return out;
  }

  // The ML-Agents import's options from the flags.
  core::MlAgentsImportOptions mlagentsOptions() const {
    if (m_mlagentsConfig.empty()) {
      const char* orphan = !m_behaviour.empty()       ? "--behavior"
                           : m_ignoreUnsupported      ? "--mlagents-ignore-unsupported"
                           : !m_numLayersRule.empty() ? "--mlagents-num-layers"
                                                      : nullptr;
      if (orphan) throw core::InputError({"", 0, 0, orphan}, "needs --mlagents-config FILE");
    }
    core::MlAgentsImportOptions options;
    options.behaviour = m_behaviour;
    options.ignoreUnsupported = m_ignoreUnsupported;
    if (!m_numLayersRule.empty()) {
      const auto& names = core::mlAgentsLayerRuleNames();
      const auto found =
          std::find_if(names.begin(), names.end(), [&](const auto& n) { return n.first == m_numLayersRule; });
      if (found == names.end())
        throw core::InputError({"", 0, 0, "--mlagents-num-layers"},
                               "unknown rule '" + m_numLayersRule + "'; expected at_least_two or exact");
      options.layerRule = found->second;
    }
    return options;
  }

  std::unique_ptr<core::Session> startNewRun() const {
    core::RunConfigSources sources;
    sources.file = m_configFile;
    sources.sceneId = m_scene;
    sources.algorithmId = m_algorithm;
    sources.overrides = overrides(true);
    sources.presetDir = presetDir();
    const core::MlAgentsImportOptions options = mlagentsOptions();
    core::RunConfig config;
    if (m_mlagentsConfig.empty()) {
      config = core::resolveRunConfig(appCatalog(), sources);
    } else {
      // The mapping is printed before the run folder exists, so a refused key writes nothing.
      core::MlAgentsImport import;
      config = core::resolveMlAgentsRunConfig(appCatalog(), sources, m_mlagentsConfig, options, import);
      std::cout << core::formatMlAgentsMapping(import) << std::flush;
    }
    const std::filesystem::path out = m_out.empty() ? defaultRunFolder(config) : folderArgument(m_out);
    return std::make_unique<core::Session>(appCatalog(), std::move(config), out);
  }

  std::unique_ptr<core::Session> resumeRun() const {
    // A resumed run keeps its stored config; only the length of the run may change.
    const char* conflicting = !m_configFile.empty()       ? "CONFIG"
                              : !m_scene.empty()          ? "--scene"
                              : !m_algorithm.empty()      ? "--algo"
                              : !m_sets.empty()           ? "--set"
                              : !m_seed.empty()           ? "--seed"
                              : !m_out.empty()            ? "--out"
                              : !m_mlagentsConfig.empty() ? "--mlagents-config"
                                                          : nullptr;
    if (conflicting)
      throw core::InputError({"", 0, 0, "--resume"},
                             std::string("continues a run with the config stored in its checkpoint; ") + conflicting +
                                 " cannot be combined with it (only --steps can)");
    return core::Session::resumeRun(appCatalog(), folderArgument(m_resume), overrides(false));
  }

  std::string m_configFile, m_scene, m_algorithm, m_steps, m_seed, m_out, m_resume;
  std::vector<std::string> m_sets;
  std::string m_sceneFile;
  std::string m_mlagentsConfig, m_behaviour, m_numLayersRule;
  bool m_ignoreUnsupported = false;
};

}  // namespace

std::unique_ptr<Command> makeTrainCommand() { return std::make_unique<TrainCommand>(); }

}  // namespace dojo::app
