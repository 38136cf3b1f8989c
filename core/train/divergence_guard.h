#pragma once
// The divergence guard: finds the first NaN or infinity in a learner's published statistics or its
// trained parameters, so the session can pause before a non-finite state reaches a checkpoint.

#include <optional>
#include <string>

#include "core/rl/common/algorithm.h"

namespace dojo::core {

/// A non-finite value the guard found.
struct Divergence {
  /// What held it: a train.csv statistic ("train/value_loss") or "parameters/<block>" ("parameters/actor").
  std::string statistic;
  /// The value: NaN, +inf or −inf (the first non-finite one of a parameter block).
  double value = 0.0;
  /// Behaviour index and name of the learner.
  int behaviour = 0;
  std::string behaviourName;
  /// Session step and learner update (1-based, as train.csv's `update`) at which it was found.
  long long step = 0;
  long long update = 0;
  /// The newest step checkpoint with finite weights, relative to the run folder ("" when none).
  std::string lastGoodCheckpoint;

  /// "nan", "inf" or "-inf".
  std::string valueText() const;
  /// One line naming the statistic, value, step, update and behaviour, and the checkpoint to fork from.
  std::string message() const;
};

/// The first statistic of `stats` that is NaN or infinite, as a Divergence with statistic and value set.
std::optional<Divergence> firstNonFiniteStatistic(const rl::UpdateStats& stats);

/// The first parameter block of `learner` holding a NaN or an infinity (statistic "parameters/<name>").
std::optional<Divergence> firstNonFiniteParameter(const rl::Algorithm& learner);

}  // namespace dojo::core
