// Every scene of this build, one line each. This is the only list of scenes.
#include "core/env/scene_registry.h"

namespace dojo::core {

const SceneRegistry& sceneRegistry() {
  static const SceneRegistry registry = [] {
    SceneRegistry r;
    return r;
  }();
  return registry;
}

}  // namespace dojo::core
