#pragma once
// The catalog of the robodojo executable: every scene and every algorithm of this build.

#include "core/train/catalog.h"

namespace dojo::app {

/// The studio's and the CLI's catalog, filled on first use with scenes::registerAll and
/// rl::registerAll and kept for the life of the process (sessions keep references into it).
const core::Catalog& appCatalog();

}  // namespace dojo::app
