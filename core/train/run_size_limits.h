#pragma once
// Size limits of a run, checked before anything is built or written: every value inside its own
// range can still ask for terabytes together (a million hidden layers, 1024 copies of a scene with
// 64 stacked 1024 x 1024 colour frames). Such a run is refused as bad input instead of running out
// of memory.

#include <utility>
#include <vector>

#include "core/env/space.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// Values in one agent's observation at most.
inline constexpr long long kMaxObservationValues = 1LL << 24;
/// Values in the observations of all agents of one step at most (n_envs copies).
inline constexpr long long kMaxStepObservationValues = 1LL << 27;
/// Weights of the hidden layers one network shape key (net_arch*) may ask for.
inline constexpr long long kMaxNetworkWeights = 1LL << 26;

/// Throws InputError whose key names the offending setting ("scene.params", "trainer.n_envs" or
/// "algorithm.<net_arch key>"), without file or line: the caller knows where the key was written.
/// `observed` holds each behaviour's observation and action space as the learner sees them.
void checkRunSizeLimits(const RunConfig& config, const std::vector<std::pair<Space, Space>>& observed);

}  // namespace dojo::core
