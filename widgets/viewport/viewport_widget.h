#pragma once
// ViewportWidget: the interactive 3D view of a scene (orbit/pan/zoom, follow, pick, screenshot).

#include <optional>

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QPoint>

#include "core/base/external_push.h"
#include "core/base/render_description.h"
#include "widgets/viewport/edit_target.h"
#include "widgets/viewport/orbit_camera.h"
#include "widgets/viewport/push_drag.h"
#include "widgets/viewport/scene_draw_list.h"
#include "widgets/viewport/viewport_edit_controller.h"
#include "widgets/viewport/viewport_renderer.h"

namespace dojo::widgets {

/// Shows a RenderDescription at the latest PoseSnapshot, z up, in metres, over a ground grid with
/// XYZ axes. Mouse: left drag orbits, middle drag or shift + left drag pans, right drag or the wheel
/// zooms, a left click selects the body under the cursor (empty space clears). Keys: R resets the
/// view, F follows the selected body (again: stop following). Edit mode (setEditMode) adds selecting
/// and dragging EditTargets with the left button (see ViewportEditController); Escape cancels a drag.
/// Call everything from the GUI thread.
class ViewportWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  /// Requests an OpenGL 3.3 core profile context with depth buffer and 4× multisampling.
  explicit ViewportWidget(QWidget* parent = nullptr);
  /// Frees the GL objects in the widget's context.
  ~ViewportWidget() override;

  /// Replaces the scene; clears the selection and follow mode and resets the view.
  void setRenderDescription(const core::RenderDescription& description);
  /// Replaces the scene like setRenderDescription but keeps the camera, selection and follow mode (for editors that
  /// rebuild the scene after every edit).
  void replaceRenderDescription(const core::RenderDescription& description);
  /// Updates the poses (a copy, at most ~30 Hz) and schedules a repaint.
  void setPoses(const core::PoseSnapshot& snapshot);
  /// The scene data as drawn.
  const SceneDrawList& drawList() const { return m_scene; }

  /// The camera, for tests and for saving/restoring views; call update() after changing it.
  OrbitCamera& camera() { return m_camera; }
  /// The camera.
  const OrbitCamera& camera() const { return m_camera; }
  /// Moves the camera back to the description's cameraTarget and cameraDistance.
  void resetView();

  /// Keeps the camera target on body `index` as it moves (−1 or out of range: stop following).
  void setFollowBody(int index);
  /// The followed body, or −1.
  int followBody() const { return m_followBody; }

  /// Shows or hides the frames-per-second counter in the top-left corner.
  void setShowFps(bool show);
  /// True when the FPS counter is shown.
  bool showFps() const { return m_showFps; }
  /// Frames painted per second over the last measured second (0 before the first second).
  double fps() const { return m_fps; }

  /// Selects body `index` (−1 or out of range clears) and emits bodySelected when it changes.
  void selectBody(int index);
  /// The selected body, or −1.
  int selectedBody() const { return m_selectedBody; }
  /// The selected body's latest pose, or nothing when no body is selected.
  std::optional<core::Pose> selectedPose() const;
  /// One line for an info label: name, position in metres and orientation as roll/pitch/yaw in degrees.
  QString selectedBodyInfo() const;

  /// The body under a point in widget coordinates, or −1.
  int bodyAt(const QPoint& position) const;
  /// Renders the current frame and writes it as PNG; false when it could not be written.
  bool screenshot(const QString& path);

  /// Turns the editing interactions on or off (off: the viewer behaves exactly as today).
  void setEditMode(bool on);
  /// True while edit mode is on.
  bool editMode() const;
  /// The things that can be selected and dragged in edit mode; clears the edit selection when the count changes.
  void setEditTargets(const std::vector<EditTarget>& targets);
  /// Selects target `index` (−1 clears) without emitting editTargetSelected.
  void selectEditTarget(int index);
  /// The selected edit target, or −1.
  int selectedEditTarget() const;
  /// Grid step for dragging, m (0 = off; default 0.05); rotation snaps to 15° steps. Holding Shift while dragging
  /// disables snapping.
  void setSnapStep(float metres);
  /// The grid step in metres (0 = off).
  float snapStep() const;
  /// Bodies drawn with a warning tint and outline (for overlap / outside / mass-ratio warnings).
  void setHighlightedBodies(const std::vector<int>& bodies);

  /// Ctrl+left drag on a body pushes it (the Train tab): pushMoved while dragging, pushReleased at
  /// the end, the spring drawn as a line. Off by default and in edit mode.
  void setPushEnabled(bool on);
  /// The spring's stiffness (N/m) and force cap (N) of later pushes.
  void setPushSpring(double stiffness, double maxForce);
  /// The push in progress (body −1 when none).
  core::PushSpring currentPush() const;

  /// 640 × 480.
  QSize sizeHint() const override;
  /// True when initializeGL compiled the shaders (false before the first show or on a bad context).
  bool isRendererReady() const { return m_renderer.isInitialized(); }

 signals:
  /// The selection changed; index −1 and an empty name mean none.
  void bodySelected(int index, const QString& name);
  /// New poses arrived while a body is selected (read selectedPose() or selectedBodyInfo()).
  void selectedPoseChanged();
  /// The user clicked a target (or empty space: −1).
  void editTargetSelected(int index);
  /// Live while dragging: the proposed pose of target `index` (already snapped).
  void editTargetDragged(int index, const dojo::core::Pose& pose);
  /// Drag released: the pose before and after (not emitted when nothing moved or on Escape, which restores the start
  /// pose and emits editTargetDragCancelled).
  void editTargetDragFinished(int index, const dojo::core::Pose& before, const dojo::core::Pose& after);
  /// A drag was cancelled with Escape; the target is back at its start pose.
  void editTargetDragCancelled(int index);
  /// A push started or its target moved (Ctrl+left drag on a body, push enabled).
  void pushMoved(const dojo::core::PushSpring& spring);
  /// The push ended (the button was released).
  void pushReleased();

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void releaseGl();
  OrbitCamera sizedCamera() const;
  void paintOverlay();
  void countFrame();

  SceneDrawList m_scene;
  OrbitCamera m_camera;
  ViewportRenderer m_renderer;
  bool m_customMeshesDirty = true;
  int m_selectedBody = -1;
  int m_followBody = -1;

  // Mouse drag state.
  Qt::MouseButton m_dragButton = Qt::NoButton;
  QPoint m_pressPosition;
  QPoint m_lastPosition;
  bool m_dragged = false;

  // Edit mode: the controller owns edit selection and drags; the widget forwards left-button gestures.
  ViewportEditController m_edit;
  bool m_editMode = false;
  bool m_editGesture = false;
  bool m_pressHitTarget = false;
  std::vector<int> m_highlightedBodies;

  // Ctrl+drag pushes.
  PushDrag m_push;
  bool m_pushEnabled = false;
  double m_pushStiffness = 100.0;
  double m_pushMaxForce = 300.0;

  // FPS counter.
  bool m_showFps = false;
  QElapsedTimer m_fpsTimer;
  int m_framesSinceTick = 0;
  double m_fps = 0.0;
};

}  // namespace dojo::widgets
