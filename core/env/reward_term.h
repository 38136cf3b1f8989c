#pragma once
// Reward terms are data: reward = Σ weight · term, each term logged as reward/<key>.

#include <string>
#include <vector>

#include "core/params/param_spec.h"

namespace dojo::core {

/// Declares one named reward term of a scene; its weight is a Live parameter of the run's
/// `reward:` section, and its unweighted value is reported every step.
struct RewardTermSpec {
  /// Stable snake_case key: the YAML key under `reward:` and the metric `reward/<key>`.
  std::string key;
  /// Human label.
  std::string label;
  /// One sentence: what the term measures, with units.
  std::string help;
  /// The weight that reproduces the scene's reference reward.
  double defaultWeight = 1.0;
};

/// The ParamSpecs of the `reward:` section: one Live float weight per term.
std::vector<ParamSpec> rewardWeightSpecs(const std::vector<RewardTermSpec>& terms);

}  // namespace dojo::core
