#pragma once
// The algorithm registry of the core/rl tests: every algorithm of this build, no scenes.

#include "core/rl/register_algorithms.h"

namespace dojo::rl {

/// Every algorithm, filled on first use with rl::registerAll and kept for the whole test program.
inline const AlgorithmRegistry& testAlgorithms() {
  static const AlgorithmRegistry filled = [] {
    AlgorithmRegistry r;
    registerAll(r);
    return r;
  }();
  return filled;
}

}  // namespace dojo::rl
