#pragma once
// The catalog: the scenes and algorithms one program offers, passed to everything that picks them by id.

#include <string>

#include "core/base/input_error.h"
#include "core/env/scene_registry.h"
#include "core/rl/common/algorithm.h"

namespace dojo::core {

/// The scene and algorithm registries a program (the studio, the CLI, a test) works with. It owns
/// both registries by value and is filled once by its owner: app/ and tests call
/// `scenes::registerAll(catalog.scenes)` and `rl::registerAll(catalog.algorithms)`, core tests
/// register small test scenes instead. Core code only ever receives a `const Catalog&`, so core/
/// links without scenes/. Sessions, study runners and anything else that takes one keep the
/// reference (and pointers to its entries): the catalog must outlive them, which a program's
/// single long-lived catalog (e.g. a function-local static) ensures.
struct Catalog {
  /// The scenes, in registration order.
  SceneRegistry scenes;
  /// The algorithms, in registration order.
  rl::AlgorithmRegistry algorithms;

  /// The scene with this id; throws InputError at `where` with a "did you mean" otherwise.
  const SceneEntry& scene(const std::string& id, const InputLocation& where = {}) const {
    return scenes.find(id, where, "scene");
  }
  /// The algorithm with this id; throws InputError at `where` with a "did you mean" otherwise.
  const rl::AlgorithmEntry& algorithm(const std::string& id, const InputLocation& where = {}) const {
    return algorithms.find(id, where, "algorithm");
  }
};

}  // namespace dojo::core
