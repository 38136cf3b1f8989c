#include "core/env/reward_term.h"

namespace dojo::core {

std::vector<ParamSpec> rewardWeightSpecs(const std::vector<RewardTermSpec>& terms) {
  // One Live float per term; the help text says what the term measures.
  std::vector<ParamSpec> specs;
  for (const auto& term : terms) {
    ParamSpec spec;
    spec.key = term.key;
    spec.label = term.label;
    spec.help = "Weight of reward term '" + term.key + "': " + term.help;
    spec.group = "Reward";
    spec.when = ApplyWhen::Live;
    spec.type = ParamType::Float;
    spec.defaultValue = term.defaultWeight;
    spec.min = -1e6;
    spec.max = 1e6;
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace dojo::core
