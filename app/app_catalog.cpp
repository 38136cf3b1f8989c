#include "app/app_catalog.h"

#include "core/rl/register_algorithms.h"
#include "scenes/all_scenes.h"

namespace dojo::app {

const core::Catalog& appCatalog() {
  // Filled once, thread-safely, on first use; never destroyed before the sessions using it.
  static const core::Catalog catalog = [] {
    core::Catalog filled;
    scenes::registerAll(filled.scenes);
    rl::registerAll(filled.algorithms);
    return filled;
  }();
  return catalog;
}

}  // namespace dojo::app
