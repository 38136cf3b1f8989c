#include "widgets/viewport/viewport_edit_controller.h"

#include <algorithm>
#include <cmath>

#include "widgets/viewport/body_picker.h"
#include "widgets/viewport/drag_math.h"

namespace dojo::widgets {

void ViewportEditController::setTargets(const std::vector<EditTarget>& targets) {
  // A new count means a different scene: nothing selected, nothing dragged.
  if (targets.size() != m_targets.size()) {
    m_selected = -1;
    m_drag.reset();
    m_hovered = GizmoHandle::None;
  }
  m_targets = targets;
}

void ViewportEditController::select(int index) {
  if (!validTarget(index)) index = -1;
  if (m_drag && m_drag->target != index) m_drag.reset();
  if (index != m_selected) m_hovered = GizmoHandle::None;
  m_selected = index;
}

void ViewportEditController::setSnapStep(float metres) {
  m_snapStep = std::isfinite(metres) && metres > 0.0f ? metres : 0.0f;
}

int ViewportEditController::targetOfBody(int body) const {
  if (body < 0) return -1;
  for (std::size_t t = 0; t < m_targets.size(); ++t) {
    const std::vector<int>& bodies = m_targets[t].bodies;
    if (std::find(bodies.begin(), bodies.end(), body) != bodies.end()) return static_cast<int>(t);
  }
  return -1;
}

ViewportEditController::Press ViewportEditController::press(const Eigen::Vector2f& pixel, const OrbitCamera& camera,
                                                            const SceneDrawList& scene) {
  m_drag.reset();
  const Ray ray = camera.rayThroughPixel(pixel.x(), pixel.y());
  std::optional<Drag> drag;
  int target = -1;

  // The selected target's gizmo handles come first: they are drawn over everything.
  if (const std::optional<GizmoView> view = gizmo(camera)) {
    const GizmoHandle handle = EditGizmo::pick(camera, *view, pixel);
    if (handle != GizmoHandle::None) {
      drag = grabHandle(handle, ray);
      target = m_selected;
    }
  }

  // Otherwise the nearest body under the cursor, if it belongs to a target, selects that target;
  // a movable one is dragged on the horizontal plane through the grab point.
  bool clicked = false;
  if (!drag) {
    const int body = BodyPicker::pick(scene, ray);
    target = targetOfBody(body);
    if (target < 0) return Press::None;
    clicked = true;
    m_selected = target;
    m_hovered = GizmoHandle::None;
    if (m_targets[static_cast<std::size_t>(target)].movable) {
      const float t =
          BodyPicker::hitDistance(scene.description().bodies[static_cast<std::size_t>(body)], scene.pose(body), ray);
      const Eigen::Vector3f grab = ray.origin + t * ray.direction;
      drag.emplace();
      drag->planeHeight = grab.z();
      drag->grabOffset = m_targets[static_cast<std::size_t>(target)].pose.position - grab;
    }
  }

  // The start poses of the target and of each of its bodies, for rigid moves and for cancelling.
  if (drag) {
    const EditTarget& owner = m_targets[static_cast<std::size_t>(target)];
    drag->target = target;
    drag->pressPixel = pixel;
    drag->start = drag->current = owner.pose;
    drag->bodies = owner.bodies;
    for (int body : owner.bodies)
      drag->bodyStarts.push_back(body >= 0 && body < scene.bodyCount() ? scene.pose(body) : core::Pose{});
    m_drag = std::move(drag);
  }
  // Report the click last: the receiver may already replace the targets.
  if (clicked && m_callbacks.selected) m_callbacks.selected(target);
  if (m_drag) return Press::Grabbed;
  return clicked ? Press::Selected : Press::None;
}

std::optional<ViewportEditController::Drag> ViewportEditController::grabHandle(GizmoHandle handle,
                                                                               const Ray& ray) const {
  Drag drag;
  drag.handle = handle;
  const core::Pose& pose = m_targets[static_cast<std::size_t>(m_selected)].pose;
  if (handle == GizmoHandle::YawRing) {
    // The ring turns by the cursor's angle around the centre on the horizontal plane.
    const std::optional<Eigen::Vector3f> hit = DragMath::intersectPlane(ray, pose.position, Eigen::Vector3f::UnitZ());
    if (!hit) return std::nullopt;
    drag.lastAngle = DragMath::yawAround(*hit, pose.position);
    return drag;
  }
  // An arrow moves by how far the closest point on its axis line travels.
  const std::optional<float> s = DragMath::closestOnAxis(ray, pose.position, EditGizmo::axisOf(handle));
  if (!s) return std::nullopt;
  drag.axisStart = *s;
  return drag;
}

bool ViewportEditController::move(const Eigen::Vector2f& pixel, bool shift, const OrbitCamera& camera,
                                  SceneDrawList& scene) {
  if (!m_drag || m_drag->cancelled) return false;
  // Nothing moves until the cursor leaves the click slop.
  if (!m_drag->started) {
    if ((pixel - m_drag->pressPixel).cwiseAbs().sum() <= kClickSlop) return false;
    m_drag->started = true;
  }
  const std::optional<core::Pose> pose = proposal(camera.rayThroughPixel(pixel.x(), pixel.y()), !shift);
  if (!pose || !DragMath::differs(*pose, m_drag->current)) return false;
  m_drag->current = *pose;
  applyPose(*pose, scene);
  if (m_callbacks.dragged) m_callbacks.dragged(m_drag->target, *pose);
  return true;
}

std::optional<core::Pose> ViewportEditController::proposal(const Ray& ray, bool snap) {
  Drag& drag = *m_drag;
  const float step = snap ? m_snapStep : 0.0f;
  core::Pose pose = drag.start;
  if (drag.handle == GizmoHandle::None) {
    // Body drag: follow the grab point on its horizontal plane; x and y snap to the grid.
    const std::optional<Eigen::Vector3f> hit =
        DragMath::intersectPlane(ray, Eigen::Vector3f(0, 0, drag.planeHeight), Eigen::Vector3f::UnitZ());
    if (!hit) return std::nullopt;
    const Eigen::Vector3f position = *hit + drag.grabOffset;
    pose.position.x() = DragMath::snap(position.x(), step);
    pose.position.y() = DragMath::snap(position.y(), step);
    return pose;
  }
  if (drag.handle == GizmoHandle::YawRing) {
    // Ring drag: accumulate the cursor's turn (so it can pass ±180°), then snap the absolute yaw.
    const std::optional<Eigen::Vector3f> hit =
        DragMath::intersectPlane(ray, drag.start.position, Eigen::Vector3f::UnitZ());
    if (!hit) return std::nullopt;
    const float angle = DragMath::yawAround(*hit, drag.start.position);
    drag.turned += DragMath::wrapAngle(angle - drag.lastAngle);
    drag.lastAngle = angle;
    const float startYaw = DragMath::yawOf(drag.start.orientation);
    const float yaw = DragMath::snap(startYaw + drag.turned, snap ? DragMath::kYawSnapStep : 0.0f);
    return DragMath::rotatedAboutZ(drag.start, yaw - startYaw);
  }
  // Arrow drag: only the arrow's coordinate changes, snapped to the grid.
  const int axis = EditGizmo::axisIndex(drag.handle);
  const std::optional<float> s = DragMath::closestOnAxis(ray, drag.start.position, EditGizmo::axisOf(drag.handle));
  if (!s) return std::nullopt;
  pose.position[axis] = DragMath::snap(drag.start.position[axis] + *s - drag.axisStart, step);
  return pose;
}

void ViewportEditController::applyPose(const core::Pose& pose, SceneDrawList& scene) {
  // Every body of the target follows the target's motion from its start pose.
  core::PoseSnapshot snapshot{scene.poses()};
  for (std::size_t k = 0; k < m_drag->bodies.size(); ++k) {
    const int body = m_drag->bodies[k];
    if (body < 0 || body >= scene.bodyCount()) continue;
    snapshot.poses[static_cast<std::size_t>(body)] = DragMath::carried(m_drag->bodyStarts[k], m_drag->start, pose);
  }
  scene.setPoses(snapshot);
}

void ViewportEditController::release() {
  if (!m_drag) return;
  const Drag drag = std::move(*m_drag);
  m_drag.reset();
  if (drag.cancelled || !DragMath::differs(drag.current, drag.start)) return;
  // The target now sits at the new pose until the editor sends new targets.
  if (validTarget(drag.target)) m_targets[static_cast<std::size_t>(drag.target)].pose = drag.current;
  if (m_callbacks.finished) m_callbacks.finished(drag.target, drag.start, drag.current);
}

bool ViewportEditController::cancel(SceneDrawList& scene) {
  if (!m_drag || m_drag->cancelled) return false;
  // Back to the start poses; the rest of the gesture is ignored until the button is released.
  applyPose(m_drag->start, scene);
  m_drag->current = m_drag->start;
  m_drag->cancelled = true;
  if (m_callbacks.cancelled) m_callbacks.cancelled(m_drag->target);
  return true;
}

void ViewportEditController::clickEmpty() {
  m_selected = -1;
  m_hovered = GizmoHandle::None;
  if (m_callbacks.selected) m_callbacks.selected(-1);
}

bool ViewportEditController::hover(const Eigen::Vector2f& pixel, const OrbitCamera& camera) {
  if (m_drag) return false;
  const std::optional<GizmoView> view = gizmo(camera);
  const GizmoHandle handle = view ? EditGizmo::pick(camera, *view, pixel) : GizmoHandle::None;
  const bool changed = handle != m_hovered;
  m_hovered = handle;
  return changed;
}

bool ViewportEditController::clearHover() {
  const bool changed = m_hovered != GizmoHandle::None;
  m_hovered = GizmoHandle::None;
  return changed;
}

std::optional<GizmoView> ViewportEditController::gizmo(const OrbitCamera& camera) const {
  if (!validTarget(m_selected) || !m_targets[static_cast<std::size_t>(m_selected)].movable) return std::nullopt;
  // During a drag the gizmo rides on the proposed pose and shows the grabbed handle.
  const bool dragging = m_drag && m_drag->target == m_selected;
  const Eigen::Vector3f centre =
      dragging ? m_drag->current.position : m_targets[static_cast<std::size_t>(m_selected)].pose.position;
  const GizmoHandle active = dragging ? m_drag->handle : m_hovered;
  return EditGizmo::viewAt(camera, centre, active);
}

std::vector<int> ViewportEditController::selectedBodies() const {
  return validTarget(m_selected) ? m_targets[static_cast<std::size_t>(m_selected)].bodies : std::vector<int>{};
}

}  // namespace dojo::widgets
