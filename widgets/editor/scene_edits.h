#pragma once
// Plain edits of a SceneDescription (no Qt): add from the palette, delete, duplicate, rename, read
// an item's properties as a ParamSet and set one of them, move. The undo commands call these.

#include <string>
#include <vector>

#include "core/params/param_set.h"
#include "core/sim/scene_file.h"

namespace dojo::widgets {

/// One editable entry of a scene: a body, a robot or a marker, by its index in its list.
struct SceneItem {
  enum class Kind { None, Body, Robot, Marker };
  Kind kind = Kind::None;
  /// Index in SceneDescription::bodies, robots or markers; −1 for none.
  int index = -1;
  /// True for a real item.
  bool valid() const { return kind != Kind::None && index >= 0; }
  bool operator==(const SceneItem&) const = default;
};

/// What the palette can add.
enum class PaletteKind { Box, Sphere, Cylinder, Capsule, Marker, SpawnArea, Robot };

/// Number of items of a kind in the scene.
int sceneItemCount(const sim::SceneDescription& scene, SceneItem::Kind kind);
/// True when the item exists in the scene.
bool sceneItemExists(const sim::SceneDescription& scene, const SceneItem& item);
/// The item's name (empty for an invalid item).
std::string sceneItemName(const sim::SceneDescription& scene, const SceneItem& item);
/// The body, robot or marker with this name (names are unique over all three), or an invalid item.
SceneItem findSceneItem(const sim::SceneDescription& scene, const std::string& name);
/// `base` when no item uses it, else `base_2`, `base_3`, ... (a trailing `_N` of base is replaced).
std::string uniqueSceneName(const sim::SceneDescription& scene, const std::string& base);

/// Adds a palette item resting on the plane z = `groundZ` at (x, y) of `position`; `builder` names
/// the robot builder for PaletteKind::Robot. Returns the new item; throws InputError for an unknown builder.
SceneItem addPaletteItem(sim::SceneDescription& scene, PaletteKind kind, const Eigen::Vector3f& position,
                         const std::string& builder = {}, float groundZ = 0.0f);
/// Height of the highest top surface of a static box under (x, y), ignoring rotation, or 0 (the
/// ground) when there is none; new items are put there.
float supportHeight(const sim::SceneDescription& scene, float x, float y);
/// Removes an item (no-op for an invalid one).
void deleteSceneItem(sim::SceneDescription& scene, const SceneItem& item);
/// Appends a copy named uniquely and shifted by `offset` (m); returns the copy.
SceneItem duplicateSceneItem(sim::SceneDescription& scene, const SceneItem& item,
                             const Eigen::Vector3f& offset = Eigen::Vector3f(0.1f, 0.1f, 0.0f));
/// Renames an item; throws InputError (key "name") for an empty name or one another item uses.
void renameSceneItem(sim::SceneDescription& scene, const SceneItem& item, const std::string& name);

/// The item's own properties (name, pose, shape, material ... for bodies; name, pose for robots;
/// name, kind, position, size for markers) as a validated ParamSet; positions in m, rotations as
/// roll/pitch/yaw in degrees.
core::ParamSet sceneItemProperties(const sim::SceneDescription& scene, const SceneItem& item);
/// A robot's builder parameters (an empty set for other items).
core::ParamSet sceneRobotParams(const sim::SceneDescription& scene, const SceneItem& item);
/// Sets one property; keys are those of sceneItemProperties, or "params.<key>" for a robot builder's
/// parameter. Throws InputError (with the key) for a value that is invalid or inconsistent.
void setSceneItemProperty(sim::SceneDescription& scene, const SceneItem& item, const std::string& key,
                          const core::ParamValue& value);

/// The item's pose (markers: position, identity orientation).
core::Pose sceneItemPose(const sim::SceneDescription& scene, const SceneItem& item);
/// Moves an item (markers take the position only).
void setSceneItemPose(sim::SceneDescription& scene, const SceneItem& item, const core::Pose& pose);

/// Roll, pitch, yaw in degrees of a quaternion, in the scene file's z-y-x convention.
Eigen::Vector3f rpyDegrees(const Eigen::Quaternionf& q);
/// The quaternion of roll, pitch, yaw in degrees (z-y-x, as the scene file reads rpy_deg).
Eigen::Quaternionf fromRpyDegrees(const Eigen::Vector3f& rpy);

}  // namespace dojo::widgets
