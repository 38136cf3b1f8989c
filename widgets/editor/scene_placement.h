#pragma once
// Where a new palette item goes: at the requested point, or the nearest free spot beside it.

#include <string>

#include "core/sim/scene_file.h"
#include "widgets/editor/scene_edits.h"

namespace dojo::widgets {

/// The (x, y) nearest to `position` on a grid of `step` metres (tried outwards along y, then x, up
/// to 10 steps) where the new item, standing on supportHeight, overlaps nothing; `position` when
/// every spot overlaps or the item is a marker. z of the result is the support height.
Eigen::Vector3f freeSpotNear(const sim::SceneDescription& scene, PaletteKind kind, const std::string& builder,
                             const Eigen::Vector3f& position, float step);

}  // namespace dojo::widgets
