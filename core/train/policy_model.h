#pragma once
// A policy-only model: per behaviour its spaces, observation normalization, action rule and
// network — what `robodojo export` writes (JSON or ONNX) and what `robodojo eval --model` reads.

#include <optional>
#include <string>
#include <vector>

#include "core/env/space.h"
#include "core/nn/network.h"
#include "core/train/restored_run.h"

namespace dojo::core {

/// Observation normalization as VecNormalize applied it: clip((x − mean) / √(var + epsilon), ±clip).
struct ObservationNormalization {
  Eigen::VectorXd mean;
  Eigen::VectorXd var;
  double epsilon = 1e-8;
  double clip = 10.0;
  /// Samples the statistics were computed from (informative only).
  double count = 0.0;
};

/// One behaviour's deterministic policy.
struct BehaviourModel {
  /// The behaviour's name, e.g. "agent" or "left_hand".
  std::string name;
  Space observationSpace;
  Space actionSpace;
  /// Present when the run normalized observations; applied before the network.
  std::optional<ObservationNormalization> normalization;
  /// How network outputs become an action: "argmax", "multi_argmax", "clip" or "tanh_rescale"
  /// (rl::PolicyExport describes each).
  std::string actionRule;
  /// The policy network, a copy with its parameters and layer state.
  nn::Network network;
};

/// A whole model file's contents.
struct PolicyModel {
  /// The scene and algorithm ids it was trained with, and the training step.
  std::string scene;
  std::string algorithm;
  long long step = 0;
  std::vector<BehaviourModel> behaviours;
};

/// The policies of a restored run. Throws InputError naming the checkpoint when a learner has no
/// exportable policy (e.g. ASE's table-free rule, the random baselines).
PolicyModel policyModelOf(const RestoredRun& run);

/// The deterministic actions of `behaviour` for raw (unnormalized) observations, one per column:
/// normalization, the network, then the action rule — what predict() gives on normalized input.
void evaluatePolicy(BehaviourModel& behaviour, const Eigen::MatrixXf& rawObservations, Eigen::MatrixXf& actions);

/// The names of the action rules a model may use.
bool isKnownActionRule(const std::string& rule);

}  // namespace dojo::core
