#pragma once
// ViewportEditController: edit-mode selection and dragging of EditTargets, without widgets or OpenGL.

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "core/base/render_description.h"
#include "widgets/viewport/edit_gizmo.h"
#include "widgets/viewport/edit_target.h"
#include "widgets/viewport/orbit_camera.h"
#include "widgets/viewport/scene_draw_list.h"

namespace dojo::widgets {

/// Turns left-button gestures into selecting and moving edit targets: press on a target's body
/// selects it and (if movable) drags it on the horizontal plane through the grab point; press on a
/// gizmo arrow moves along that world axis; press on the yaw ring turns about world z. Positions
/// snap to the grid step, yaw to 15°, unless Shift is held. While dragging it moves the target's
/// bodies in the SceneDrawList rigidly so the drag is visible before the editor rebuilds the scene.
/// The ViewportWidget forwards mouse events here and turns the callbacks into signals.
class ViewportEditController {
 public:
  /// What a left-button press did.
  enum class Press {
    /// Nothing of edit mode under the cursor: the camera gets the gesture.
    None,
    /// A target was selected but cannot be dragged: the camera may still orbit.
    Selected,
    /// A handle or a movable target was grabbed: the gesture belongs to the controller.
    Grabbed,
  };

  /// Receivers for what happens (any may be empty).
  struct Callbacks {
    /// A target (or empty space: −1) was clicked.
    std::function<void(int)> selected;
    /// Live proposed pose while dragging (already snapped).
    std::function<void(int, const core::Pose&)> dragged;
    /// A drag ended with the target moved: pose before and after.
    std::function<void(int, const core::Pose&, const core::Pose&)> finished;
    /// A drag was cancelled and the start pose restored.
    std::function<void(int)> cancelled;
  };

  /// A press and release closer than this, in pixels (Manhattan), is a click and moves nothing.
  static constexpr float kClickSlop = 4.0f;
  /// Default grid step, metres.
  static constexpr float kDefaultSnapStep = 0.05f;

  /// Sets the receivers.
  void setCallbacks(Callbacks callbacks) { m_callbacks = std::move(callbacks); }

  /// Replaces the targets; the selection (and a running drag) is kept when the count is unchanged, else cleared.
  void setTargets(const std::vector<EditTarget>& targets);
  /// The targets as last set (a finished drag updates the moved target's pose).
  const std::vector<EditTarget>& targets() const { return m_targets; }
  /// Selects target `index` (out of range: none) without calling back; ends a running drag in place.
  void select(int index);
  /// The selected target, or −1.
  int selected() const { return m_selected; }
  /// Grid step in metres (≤ 0 or non-finite: no snapping).
  void setSnapStep(float metres);
  /// Grid step in metres.
  float snapStep() const { return m_snapStep; }

  /// Left button pressed at `pixel` (widget pixels, camera sized to the widget).
  Press press(const Eigen::Vector2f& pixel, const OrbitCamera& camera, const SceneDrawList& scene);
  /// The mouse moved with the grabbing button held; Shift disables snapping. True when poses changed.
  bool move(const Eigen::Vector2f& pixel, bool shift, const OrbitCamera& camera, SceneDrawList& scene);
  /// The grabbing button was released: reports the finished drag, if anything moved.
  void release();
  /// Escape: puts the dragged target back and reports the cancel; false when nothing was being dragged.
  bool cancel(SceneDrawList& scene);
  /// A click (press and release without moving) on empty space: clears the selection and reports −1.
  void clickEmpty();
  /// The mouse moved with no button; true when the highlighted handle changed (repaint needed).
  bool hover(const Eigen::Vector2f& pixel, const OrbitCamera& camera);
  /// The mouse left the view: no handle is highlighted; true when one was.
  bool clearHover();

  /// True while a gesture grabbed by press() is held (even before it moves past the click slop).
  bool grabbing() const { return m_drag.has_value(); }
  /// The gizmo to draw, or nothing when no movable target is selected or it is behind the camera.
  std::optional<GizmoView> gizmo(const OrbitCamera& camera) const;
  /// The draw-list bodies of the selected target (empty when none).
  std::vector<int> selectedBodies() const;

 private:
  /// One running drag.
  struct Drag {
    int target = -1;
    GizmoHandle handle = GizmoHandle::None;
    Eigen::Vector2f pressPixel = Eigen::Vector2f::Zero();
    bool started = false;
    bool cancelled = false;
    core::Pose start;
    core::Pose current;
    std::vector<int> bodies;
    std::vector<core::Pose> bodyStarts;
    // Body drag: the horizontal plane's height and the offset from the grab point to the pose.
    Eigen::Vector3f grabOffset = Eigen::Vector3f::Zero();
    float planeHeight = 0.0f;
    // Arrow drag: the axis parameter of the press ray.
    float axisStart = 0.0f;
    // Ring drag: the last angle of the cursor on the ring plane and the angle turned so far.
    float lastAngle = 0.0f;
    float turned = 0.0f;
  };

  int targetOfBody(int body) const;
  bool validTarget(int index) const { return index >= 0 && index < static_cast<int>(m_targets.size()); }
  std::optional<Drag> grabHandle(GizmoHandle handle, const Ray& ray) const;
  std::optional<core::Pose> proposal(const Ray& ray, bool snap);
  void applyPose(const core::Pose& pose, SceneDrawList& scene);

  Callbacks m_callbacks;
  std::vector<EditTarget> m_targets;
  int m_selected = -1;
  float m_snapStep = kDefaultSnapStep;
  GizmoHandle m_hovered = GizmoHandle::None;
  std::optional<Drag> m_drag;
};

}  // namespace dojo::widgets
