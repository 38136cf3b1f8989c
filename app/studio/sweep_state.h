#pragma once
// What the studio shows of a sweep: the trials, the best one and Optuna's parameter importances,
// read from <sweep>/sweep_state.json (written by `scripts/sweep_worker.py status SPEC --json FILE`).

#include <QString>
#include <QStringList>
#include <QVariantMap>

#include <optional>
#include <utility>
#include <vector>

namespace dojo::app {

/// One Optuna trial of a sweep.
struct SweepTrial {
  int number = 0;
  /// COMPLETE, PRUNED, FAIL, RUNNING or WAITING.
  QString state;
  /// The objective (the last evaluation for a pruned trial); none while running or after a failure.
  std::optional<double> value;
  /// Sampled values by config key, as Optuna stores them (numbers or text).
  QVariantMap params;
  /// Seconds from start to end; none while running.
  std::optional<double> duration;
  /// The trial's run folder.
  QString runDir;
  /// The failed trial this one retries, or -1.
  int retryOf = -1;
  /// The reported evaluations as {step, value}.
  std::vector<std::pair<double, double>> intermediate;
};

/// A sweep's state at one moment.
struct SweepState {
  QString name;
  /// "maximize" or "minimize".
  QString direction;
  /// "eval_best mean_return", ...
  QString objective;
  QString storage;
  int budget = 0;
  std::vector<SweepTrial> trials;
  /// The best trial's number, or -1.
  int best = -1;
  /// Optuna's importances (fANOVA), largest first; empty until enough trials completed.
  std::vector<std::pair<QString, double>> importances;

  /// The searched parameters' keys (union over the trials, sorted).
  QStringList paramKeys() const;
  /// The trial with this number, or nullptr.
  const SweepTrial* trial(int number) const;
};

/// Reads a sweep_state.json; false with `error` set when it is missing or malformed.
bool readSweepState(const QString& path, SweepState& state, QString& error);

/// The best value after each finished trial, in trial order (for the optimization history).
std::vector<std::pair<double, double>> bestSoFar(const SweepState& state);

}  // namespace dojo::app
