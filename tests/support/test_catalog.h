#pragma once
// The catalog of every scene and algorithm of this build, for the test executables that may link
// scenes/ (tests/scenes, tests/integration, tests/alloc). Core tests use their own test catalogs.

#include "core/rl/register_algorithms.h"
#include "core/train/catalog.h"
#include "scenes/all_scenes.h"

namespace dojo::core::testing {

/// Every scene and algorithm, filled on first use and kept for the whole test program.
inline const Catalog& catalog() {
  static const Catalog filled = [] {
    Catalog c;
    scenes::registerAll(c.scenes);
    rl::registerAll(c.algorithms);
    return c;
  }();
  return filled;
}

}  // namespace dojo::core::testing
