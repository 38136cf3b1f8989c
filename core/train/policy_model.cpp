#include "core/train/policy_model.h"

#include <algorithm>
#include <cmath>

#include "core/base/input_error.h"
#include "core/env/vec_normalize.h"

namespace dojo::core {

PolicyModel policyModelOf(const RestoredRun& run) {
  PolicyModel model;
  model.scene = run.config.sceneId;
  model.algorithm = run.config.algorithmId;
  model.step = run.checkpoint.steps;
  auto* normalizer = findNormalizer(const_cast<AgentBatchEnv&>(*run.env));
  for (int b = 0; b < run.env->numBehaviours(); ++b) {
    // Spaces from the env, network and rule from the learner.
    const BehaviourInfo& info = run.env->behaviour(b);
    const rl::PolicyExport policy = run.learners[static_cast<std::size_t>(b)]->exportPolicy();
    if (policy.actionRule.empty() || !policy.network)
      throw InputError({run.checkpointPath.string()},
                       "algorithm '" + run.config.algorithmId + "' cannot export its policy");
    BehaviourModel behaviour{info.name,    info.observationSpace, info.actionSpace,
                             std::nullopt, policy.actionRule,     *policy.network};
    // The normalizer's statistics, when it normalized this behaviour's observations.
    if (normalizer) {
      const NormalizerStatistics stats = normalizer->statistics(b);
      if (stats.normalizeObservation)
        behaviour.normalization =
            ObservationNormalization{stats.obsMean, stats.obsVar, stats.epsilon, stats.clipObs, stats.obsCount};
    }
    model.behaviours.push_back(std::move(behaviour));
  }
  return model;
}

bool isKnownActionRule(const std::string& rule) {
  return rule == "argmax" || rule == "multi_argmax" || rule == "clip" || rule == "tanh_rescale";
}

void evaluatePolicy(BehaviourModel& behaviour, const Eigen::MatrixXf& rawObservations, Eigen::MatrixXf& actions) {
  // Normalize as VecNormalize did (in double, then float).
  Eigen::MatrixXf x = rawObservations;
  if (const auto& n = behaviour.normalization) {
    for (Eigen::Index c = 0; c < x.cols(); ++c)
      for (Eigen::Index r = 0; r < x.rows(); ++r)
        x(r, c) = static_cast<float>(
            std::clamp((x(r, c) - n->mean[r]) / std::sqrt(n->var[r] + n->epsilon), -n->clip, n->clip));
  }
  const Eigen::MatrixXf& out = behaviour.network.forward(x, false);
  const Space& space = behaviour.actionSpace;
  const std::string& rule = behaviour.actionRule;
  const Eigen::Index agents = x.cols();

  // Discrete rules: argmax over the whole output or over each branch's slice.
  if (rule == "argmax" || rule == "multi_argmax") {
    std::vector<int> branches = rule == "argmax" ? std::vector<int>{static_cast<int>(out.rows())} : space.nvec;
    actions.resize(static_cast<Eigen::Index>(branches.size()), agents);
    for (Eigen::Index c = 0; c < agents; ++c) {
      Eigen::Index start = 0;
      for (std::size_t k = 0; k < branches.size(); ++k) {
        Eigen::Index best = 0;
        out.col(c).segment(start, branches[k]).maxCoeff(&best);
        actions(static_cast<Eigen::Index>(k), c) = static_cast<float>(best);
        start += branches[k];
      }
    }
    return;
  }
  // Continuous rules: clip the outputs, or squash the first A with tanh and rescale to the bounds.
  const Eigen::Index dims = space.low.size();
  actions.resize(dims, agents);
  for (Eigen::Index c = 0; c < agents; ++c) {
    if (rule == "tanh_rescale")
      actions.col(c).array() =
          space.low.array() + 0.5f * (out.col(c).head(dims).array().tanh() + 1.0f) * (space.high - space.low).array();
    else
      actions.col(c) = out.col(c).head(dims).cwiseMax(space.low).cwiseMin(space.high);
  }
}

}  // namespace dojo::core
