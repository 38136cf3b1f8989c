#pragma once
// What the editor's viewport draws for a scene description: every body, every robot link and a
// translucent shape per marker, with one EditTarget per item.

#include <string>
#include <vector>

#include "core/base/render_description.h"
#include "core/sim/scene_file.h"
#include "widgets/editor/scene_edits.h"
#include "widgets/viewport/edit_target.h"

namespace dojo::widgets {

/// A scene as drawn: visuals in the order bodies, robot links, markers, camera frusta (drawn only); targets in the
/// order bodies, robots, markers.
struct SceneRender {
  core::RenderDescription description;
  /// Start poses, parallel to description.bodies.
  core::PoseSnapshot poses;
  /// One per item, parallel to `items`.
  std::vector<EditTarget> targets;
  /// The item of each target.
  std::vector<SceneItem> items;
  /// Robots whose builder refused their parameters (drawn without links), as messages.
  std::vector<std::string> errors;

  /// The target index of an item, or −1.
  int targetOf(const SceneItem& item) const;
  /// Draw-list indices of the items with these names (for highlighting warnings).
  std::vector<int> bodiesNamed(const sim::SceneDescription& scene, const std::vector<std::string>& names) const;
};

/// Builds the drawing of a scene (robots are built once, in a throwaway world, for their link shapes).
SceneRender renderScene(const sim::SceneDescription& scene);

/// A drawable with its pose.
struct PlacedVisual {
  core::BodyVisual visual;
  core::Pose pose;
};

/// What a marker is drawn as: a small translucent sphere for a point; for an area its twelve edges
/// as thin bars and a small cube at its centre (so that clicks inside the area reach the bodies in it).
std::vector<PlacedVisual> markerVisuals(const sim::SceneMarker& marker);

}  // namespace dojo::widgets
