#pragma once
// EditTarget: one thing the viewport's edit mode can select and move.

#include <vector>

#include "core/base/render_description.h"

namespace dojo::widgets {

/// One thing the editor can select and move: a body, a whole robot (several draw-list bodies), or a marker.
struct EditTarget {
  /// Draw-list body indices that belong to it (move rigidly together).
  std::vector<int> bodies;
  /// The target's own pose (a body's pose, a robot's base pose, a marker's position); the gizmo is drawn here.
  core::Pose pose;
  /// False: selectable but not draggable.
  bool movable = true;
};

}  // namespace dojo::widgets
