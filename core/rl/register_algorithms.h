#pragma once
// Registration of every algorithm of this build into a registry the caller owns.

#include "core/rl/common/algorithm.h"

namespace dojo::rl {

/// Adds every algorithm of this build to `registry`, one line per algorithm folder in
/// register_algorithms.cpp (the only list of algorithms). Throws std::logic_error when an id is
/// already registered.
void registerAll(AlgorithmRegistry& registry);

}  // namespace dojo::rl
