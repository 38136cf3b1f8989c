// robodojo eval RUN_DIR|CHECKPOINT [--episodes N] [--seed N] [--set key=value]... [--json]
// robodojo eval --model FILE [--scene S] [--episodes N] [--seed N] [--set key=value]... [--json]
//   (a JSON or ONNX model file)
//
// The evaluation protocol: a fixed, seeded sequence of episodes (core/train/episode_sequence_eval.h;
// episode k starts from the same state for every policy), scene parameters from the run's
// trainer.eval_set and then --set, and the success rate with a 95 % Wilson interval.
#include <cstdio>
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/train/episode_sequence_eval.h"
#include "core/train/eval_scene_overrides.h"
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
    sub->add_option("--seed", m_seed, "Seed of the episode sequence (default: the run's trainer.eval_seed).");
    sub->add_option("--set", m_sets,
                    "Scene parameter for the evaluation, key=value (such as scene.object_split=test); "
                    "applied after the run's trainer.eval_set. Repeatable.");
    sub->add_flag("--json", m_json, "Print one JSON object instead of text.");
    return sub;
  }

  int run() override {
    // Flags first (cheap to check), then the checkpoint, then the scene parameters of the evaluation.
    const long long episodes = m_episodes.empty() ? -1 : parseIntegerFlag(m_episodes, "--episodes", 1, 1000000);
    const long long seedFlag = m_seed.empty() ? -1 : parseIntegerFlag(m_seed, "--seed", 0, 4611686018427387904LL);
    std::vector<core::ConfigOverride> sets;
    for (const std::string& text : m_sets) sets.push_back(core::parseOverride(text, "--set"));
    if (m_model.empty() == m_target.empty())
      throw core::InputError({"", 0, 0, m_model.empty() ? "target" : "--model"},
                             "give either a run folder / checkpoint or --model FILE");
    if (!m_model.empty()) return runModel(episodes, seedFlag, sets);
    if (!m_scene.empty()) throw core::InputError({"", 0, 0, "--scene"}, "--scene goes with --model");
    core::RestoredRun run = core::restoreRun(appCatalog(), folderArgument(m_target));
    const core::TrainerConfig trainer = run.config.trainerConfig();

    // The run's evaluation parameters, then --set (scene keys only), baked into the config; one
    // copy of the scene, so episode k is agent 0's first episode from the k-th seed.
    core::RunConfig evalConfig = core::withEvalSceneOverrides(run.config);
    evalConfig.trainer.set("eval_set", std::string());
    evalConfig.trainer.set("n_envs", 1LL);
    for (const core::ConfigOverride& o : sets) core::applyOverride(evalConfig, o, {"scene"});

    // The fixed episode sequence on fresh envs.
    const int count = static_cast<int>(episodes > 0 ? episodes : trainer.evalEpisodes);
    const long long seed = seedFlag >= 0 ? seedFlag : trainer.evalSeed;
    core::Evaluator evaluator([&] { return core::makeEvaluationEnv(appCatalog(), evalConfig); });
    const core::EpisodeSequenceResult result = core::evaluateEpisodeSequence(
        evaluator, run.learnerPointers(), count, static_cast<std::uint64_t>(seed), run.env.get());

    if (m_json) {
      core::JsonObject o;
      o.string("checkpoint", run.checkpointPath.string()).string("scene", run.config.sceneId);
      o.string("algorithm", run.config.algorithmId).integer("step", run.checkpoint.steps);
      o.integer("episodes", count).integer("seed", seed);
      o.number("mean_return", result.meanReturn).number("std_return", result.sdReturn);
      o.number("mean_length", result.meanLength);
      if (result.definesSuccess) {
        o.integer("successes", result.successCount).number("success_rate", result.successRate);
        o.number("success_low", result.successInterval.low).number("success_high", result.successInterval.high);
      }
      std::cout << o.str() << std::endl;
      return kExitOk;
    }
    std::cout << "checkpoint:  " << run.checkpointPath.string() << " (step " << run.checkpoint.steps << ", "
              << run.config.sceneId << " with " << run.config.algorithmId << ")\n"
              << "episodes:    " << count << " (seed " << seed << ")\n"
              << "mean return: " << fixed(result.meanReturn, 3) << " +- " << fixed(result.sdReturn, 3) << " (SD)\n"
              << "mean length: " << fixed(result.meanLength, 1) << "\n";
    printSuccess(result, count);
    std::cout << std::flush;
    return kExitOk;
  }

 private:
  // A model file: its policies on the same fixed episode sequence in a fresh env of the scene, with
  // --set on the scene parameters, the same report as for a run.
  int runModel(long long episodes, long long seedFlag, const std::vector<core::ConfigOverride>& sets) {
    core::OpenedModel opened = core::openModelForScene(appCatalog(), m_model, m_scene, presetDir());
    const core::TrainerConfig trainer = opened.config.trainerConfig();
    core::RunConfig evalConfig = core::withEvalSceneOverrides(opened.config);
    evalConfig.trainer.set("eval_set", std::string());
    evalConfig.trainer.set("n_envs", 1LL);
    for (const core::ConfigOverride& o : sets) core::applyOverride(evalConfig, o, {"scene"});
    const int count = static_cast<int>(episodes > 0 ? episodes : trainer.evalEpisodes);
    const long long seed = seedFlag >= 0 ? seedFlag : trainer.evalSeed;
    core::Evaluator evaluator([&] { return core::makeEvaluationEnv(appCatalog(), evalConfig); });
    const core::EpisodeSequenceResult result =
        core::evaluateEpisodeSequence(evaluator, opened.pointers(), count, static_cast<std::uint64_t>(seed));
    if (m_json) {
      core::JsonObject o;
      o.string("model", m_model).string("scene", opened.config.sceneId).string("algorithm", opened.model.algorithm);
      o.integer("step", opened.model.step).integer("episodes", count).integer("seed", seed);
      o.number("mean_return", result.meanReturn).number("std_return", result.sdReturn);
      o.number("mean_length", result.meanLength);
      if (result.definesSuccess) {
        o.integer("successes", result.successCount).number("success_rate", result.successRate);
        o.number("success_low", result.successInterval.low).number("success_high", result.successInterval.high);
      }
      std::cout << o.str() << std::endl;
      return kExitOk;
    }
    std::cout << "model:       " << m_model << " (" << opened.model.algorithm << ", step " << opened.model.step
              << ") in " << opened.config.sceneId << "\n"
              << "episodes:    " << count << " (seed " << seed << ")\n"
              << "mean return: " << fixed(result.meanReturn, 3) << " +- " << fixed(result.sdReturn, 3) << " (SD)\n"
              << "mean length: " << fixed(result.meanLength, 1) << "\n";
    printSuccess(result, count);
    std::cout << std::flush;
    return kExitOk;
  }

  // The success line of the text report, when the scene defines success.
  static void printSuccess(const core::EpisodeSequenceResult& result, int count) {
    if (!result.definesSuccess) return;
    std::cout << "success:     " << fixed(100.0 * result.successRate, 1) << "% (" << result.successCount << "/" << count
              << "), 95% Wilson interval [" << fixed(100.0 * result.successInterval.low, 1) << "%, "
              << fixed(100.0 * result.successInterval.high, 1) << "%]\n";
  }

  std::string m_target, m_episodes, m_seed, m_model, m_scene;
  std::vector<std::string> m_sets;
  bool m_json = false;
};

}  // namespace

std::unique_ptr<Command> makeEvalCommand() { return std::make_unique<EvalCommand>(); }

}  // namespace dojo::app
