#include "core/train/run_size_limits.h"

#include <string>

#include "core/base/input_error.h"

namespace dojo::core {

void checkRunSizeLimits(const RunConfig& config, const std::vector<std::pair<Space, Space>>& observed) {
  const long long copies = config.trainerConfig().nEnvs;
  for (const auto& [observation, action] : observed) {
    // Observations: one agent's, then a whole step's.
    const long long values = observation.flatSize();
    if (values > kMaxObservationValues)
      throw InputError({"", 0, 0, "scene.params"}, "an observation of " + std::to_string(values) + " values (" +
                                                       observation.describe() + ") is larger than the limit of " +
                                                       std::to_string(kMaxObservationValues));
    if (values * copies > kMaxStepObservationValues)
      throw InputError({"", 0, 0, "trainer.n_envs"},
                       std::to_string(copies) + " copies of an observation of " + std::to_string(values) +
                           " values are more than the limit of " + std::to_string(kMaxStepObservationValues) +
                           " values per step");

    // Hidden layers: the input to the first layer, then layer to layer.
    for (const auto& spec : config.algorithm.specs()) {
      if (spec.type != ParamType::IntList || spec.key.rfind("net_arch", 0) != 0) continue;
      const auto& widths = std::get<std::vector<long long>>(config.algorithm.value(spec.key));
      long long weights = 0, inputs = values;
      for (const long long width : widths) {
        weights += inputs * width;
        inputs = width;
        if (weights > kMaxNetworkWeights)
          throw InputError({"", 0, 0, "algorithm." + spec.key}, "the hidden layers (" + std::to_string(widths.size()) +
                                                                    ") need more than " +
                                                                    std::to_string(kMaxNetworkWeights) + " weights");
      }
    }
  }
}

}  // namespace dojo::core
