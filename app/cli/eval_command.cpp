// robodojo eval RUN_DIR|CHECKPOINT [--episodes N] [--seed N] [--json]
// robodojo eval --model FILE [--scene S] [--episodes N] [--seed N] [--json]   (a JSON or ONNX model file)
#include <cstdio>
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/train/evaluator.h"
#include "core/train/json_text.h"
#include "core/train/model_policy.h"
#include "core/train/restored_run.h"
#include "core/train/run_env.h"

namespace dojo::app {
namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

class EvalCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand("eval", "Evaluate a checkpoint's deterministic policy.");
    sub->add_option("target", m_target, "A run folder (its newest valid checkpoint) or a .ckpt file.");
    sub->add_option("--model", m_model, "A model file (robodojo export: JSON or ONNX) to evaluate instead of a run.");
    sub->add_option("--scene", m_scene, "With --model: the scene to run it in (default: the one it was trained on).");
    sub->add_option("--episodes", m_episodes, "Episodes to run (default: the run's trainer.eval_episodes).");
    sub->add_option("--seed", m_seed, "Seed of the evaluation env (default: the run's trainer.eval_seed).");
    sub->add_flag("--json", m_json, "Print one JSON object instead of text.");
    return sub;
  }

  int run() override {
    // Flags first (cheap to check), then the checkpoint, then the episodes on a fresh env copy.
    const long long episodes = m_episodes.empty() ? -1 : parseIntegerFlag(m_episodes, "--episodes", 1, 1000000);
    const long long seed = m_seed.empty() ? -1 : parseIntegerFlag(m_seed, "--seed", 0, 4611686018427387904LL);
    if (m_model.empty() == m_target.empty())
      throw core::InputError({"", 0, 0, m_model.empty() ? "target" : "--model"},
                             "give either a run folder / checkpoint or --model FILE");
    if (!m_model.empty()) return runModel(episodes, seed);
    if (!m_scene.empty()) throw core::InputError({"", 0, 0, "--scene"}, "--scene goes with --model");
    core::RestoredRun run = core::restoreRun(appCatalog(), folderArgument(m_target));
    const core::TrainerConfig trainer = run.config.trainerConfig();
    core::Evaluator evaluator([&] { return core::makeEvaluationEnv(appCatalog(), run.config); });
    const core::EvalResult result =
        evaluator.evaluate(run.learnerPointers(), static_cast<int>(episodes > 0 ? episodes : trainer.evalEpisodes),
                           static_cast<std::uint64_t>(seed >= 0 ? seed : trainer.evalSeed), run.env.get());

    if (m_json) {
      core::JsonObject o;
      o.string("checkpoint", run.checkpointPath.string()).string("scene", run.config.sceneId);
      o.string("algorithm", run.config.algorithmId).integer("step", run.checkpoint.steps);
      o.integer("episodes", result.episodes).integer("seed", seed >= 0 ? seed : trainer.evalSeed);
      o.number("mean_return", result.meanReturn).number("std_return", result.stdReturn);
      o.number("mean_length", result.meanLength);
      if (result.definesSuccess) o.number("success_rate", result.successRate);
      std::cout << o.str() << std::endl;
      return kExitOk;
    }
    std::cout << "checkpoint:  " << run.checkpointPath.string() << " (step " << run.checkpoint.steps << ", "
              << run.config.sceneId << " with " << run.config.algorithmId << ")\n"
              << "episodes:    " << result.episodes << "\n"
              << "mean return: " << fixed(result.meanReturn, 3) << " +- " << fixed(result.stdReturn, 3) << "\n"
              << "mean length: " << fixed(result.meanLength, 1) << "\n";
    if (result.definesSuccess) std::cout << "success:     " << fixed(100.0 * result.successRate, 1) << "%\n";
    std::cout << std::flush;
    return kExitOk;
  }

 private:
  // A model file: its policies in a fresh env of the scene, the same report as for a run.
  int runModel(long long episodes, long long seed) {
    core::OpenedModel opened = core::openModelForScene(appCatalog(), m_model, m_scene, presetDir());
    const core::TrainerConfig trainer = opened.config.trainerConfig();
    core::Evaluator evaluator([&] { return core::makeEvaluationEnv(appCatalog(), opened.config); });
    const long long usedSeed = seed >= 0 ? seed : trainer.evalSeed;
    const core::EvalResult result =
        evaluator.evaluate(opened.pointers(), static_cast<int>(episodes > 0 ? episodes : trainer.evalEpisodes),
                           static_cast<std::uint64_t>(usedSeed));
    if (m_json) {
      core::JsonObject o;
      o.string("model", m_model).string("scene", opened.config.sceneId).string("algorithm", opened.model.algorithm);
      o.integer("step", opened.model.step).integer("episodes", result.episodes).integer("seed", usedSeed);
      o.number("mean_return", result.meanReturn).number("std_return", result.stdReturn);
      o.number("mean_length", result.meanLength);
      if (result.definesSuccess) o.number("success_rate", result.successRate);
      std::cout << o.str() << std::endl;
      return kExitOk;
    }
    std::cout << "model:       " << m_model << " (" << opened.model.algorithm << ", step " << opened.model.step
              << ") in " << opened.config.sceneId << "\n"
              << "episodes:    " << result.episodes << "\n"
              << "mean return: " << fixed(result.meanReturn, 3) << " +- " << fixed(result.stdReturn, 3) << "\n"
              << "mean length: " << fixed(result.meanLength, 1) << "\n";
    if (result.definesSuccess) std::cout << "success:     " << fixed(100.0 * result.successRate, 1) << "%\n";
    std::cout << std::flush;
    return kExitOk;
  }

  std::string m_target, m_episodes, m_seed, m_model, m_scene;
  bool m_json = false;
};

}  // namespace

std::unique_ptr<Command> makeEvalCommand() { return std::make_unique<EvalCommand>(); }

}  // namespace dojo::app
