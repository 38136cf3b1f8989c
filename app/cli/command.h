#pragma once
// The robodojo subcommands: each declares its options on a CLI11 subcommand and runs when chosen.

#include <memory>

#include <CLI/CLI.hpp>

namespace dojo::app {

/// Exit code for success.
inline constexpr int kExitOk = 0;
/// Exit code for an internal failure (a bug, a full disk): never for bad input.
inline constexpr int kExitInternal = 1;
/// Exit code for bad input: a config, checkpoint, actions file or flag that cannot be used.
inline constexpr int kExitBadInput = 2;

/// One subcommand of the robodojo executable.
class Command {
 public:
  virtual ~Command() = default;
  /// Adds the subcommand with its options and flags to `parent` and returns it.
  virtual CLI::App* declare(CLI::App& parent) = 0;
  /// Runs the parsed subcommand and returns the exit code; bad input throws core::InputError.
  virtual int run() = 0;
};

/// `robodojo train`: trains a scene with an algorithm into a run folder, or resumes one.
std::unique_ptr<Command> makeTrainCommand();
/// `robodojo eval`: evaluates a checkpoint's deterministic policy.
std::unique_ptr<Command> makeEvalCommand();
/// `robodojo rollout`: plays one episode from an actions file or a policy and prints every step as JSON.
std::unique_ptr<Command> makeRolloutCommand();
/// `robodojo export`: writes a checkpoint's policy as a portable JSON model.
std::unique_ptr<Command> makeExportCommand();
/// `robodojo list`: lists scenes, algorithms and parameters.
std::unique_ptr<Command> makeListCommand();
/// `robodojo replay`: opens a replay file in the player, prints its summary, or re-scores it.
std::unique_ptr<Command> makeReplayCommand();
/// `robodojo study`: runs a grid of runs x seeds in parallel, resumably, and aggregates them.
std::unique_ptr<Command> makeStudyCommand();
/// `robodojo heatmap`: writes a maze learner's mean value estimate per cell as CSV.
std::unique_ptr<Command> makeHeatmapCommand();
/// `robodojo sweep`: an Optuna hyperparameter search whose trials are robodojo train runs.
std::unique_ptr<Command> makeSweepCommand();
/// `robodojo autoencoder collect|train`: random-agent image datasets and the depth autoencoder.
std::unique_ptr<Command> makeAutoencoderCommand();
/// `robodojo urdf`: prints a URDF robot as it will be built (links, joints, collision shapes).
std::unique_ptr<Command> makeUrdfCommand();

}  // namespace dojo::app
