#pragma once
// Registration of every scene of this build into a registry the caller owns.

#include "core/env/scene_registry.h"

namespace dojo::scenes {

/// Adds every scene of this build to `registry`, one line per scene folder in all_scenes.cpp
/// (the only list of scenes). Throws std::logic_error when an id is already registered.
void registerAll(core::SceneRegistry& registry);

}  // namespace dojo::scenes
