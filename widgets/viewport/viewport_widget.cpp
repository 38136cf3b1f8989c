#include "widgets/viewport/viewport_widget.h"

#include <algorithm>
#include <cmath>

#include <QImage>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <QtDebug>

#include "widgets/viewport/body_picker.h"
#include "widgets/viewport/edit_gizmo.h"

namespace dojo::widgets {
namespace {

// A press and release closer than this (in pixels) is a click, not a drag.
constexpr int kClickSlop = 4;
// Right-drag zoom: wheel steps per pixel of vertical motion.
constexpr float kZoomStepsPerPixel = 0.02f;

// The centre of the pixel under a mouse position, as the edit controller and the camera count pixels.
Eigen::Vector2f editPixel(const QPointF& position) {
  return Eigen::Vector2f(static_cast<float>(position.x()) + 0.5f, static_cast<float>(position.y()) + 0.5f);
}

}  // namespace

ViewportWidget::ViewportWidget(QWidget* parent) : QOpenGLWidget(parent) {
  QSurfaceFormat format = QSurfaceFormat::defaultFormat();
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  setFormat(format);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  m_camera.reset(Eigen::Vector3f::Zero(), 3.0f);
  // Edit-mode reports become signals.
  ViewportEditController::Callbacks callbacks;
  callbacks.selected = [this](int index) { emit editTargetSelected(index); };
  callbacks.dragged = [this](int index, const core::Pose& pose) { emit editTargetDragged(index, pose); };
  callbacks.finished = [this](int index, const core::Pose& before, const core::Pose& after) {
    emit editTargetDragFinished(index, before, after);
  };
  callbacks.cancelled = [this](int index) { emit editTargetDragCancelled(index); };
  m_edit.setCallbacks(std::move(callbacks));
}

ViewportWidget::~ViewportWidget() { releaseGl(); }

QSize ViewportWidget::sizeHint() const { return {640, 480}; }

void ViewportWidget::setRenderDescription(const core::RenderDescription& description) {
  m_scene.setDescription(description);
  m_customMeshesDirty = true;
  m_followBody = -1;
  selectBody(-1);
  resetView();
}

void ViewportWidget::replaceRenderDescription(const core::RenderDescription& description) {
  // Same camera; selection and follow survive while their body still exists.
  m_scene.replaceDescription(description);
  m_customMeshesDirty = true;
  if (m_followBody >= m_scene.bodyCount()) m_followBody = -1;
  if (m_selectedBody >= m_scene.bodyCount()) selectBody(-1);
  update();
}

void ViewportWidget::setPoses(const core::PoseSnapshot& snapshot) {
  // Following: the target moves with the body, so earlier pans and orbits are kept.
  Eigen::Vector3f before = Eigen::Vector3f::Zero();
  if (m_followBody >= 0) before = m_scene.pose(m_followBody).position;
  m_scene.setPoses(snapshot);
  if (m_followBody >= 0) m_camera.setTarget(m_camera.target() + m_scene.pose(m_followBody).position - before);
  if (m_selectedBody >= 0) emit selectedPoseChanged();
  update();
}

void ViewportWidget::resetView() {
  const core::RenderDescription& d = m_scene.description();
  m_camera.reset(d.cameraTarget, d.cameraDistance);
  if (m_followBody >= 0) m_camera.setTarget(m_scene.pose(m_followBody).position);
  update();
}

void ViewportWidget::setFollowBody(int index) {
  m_followBody = (index >= 0 && index < m_scene.bodyCount()) ? index : -1;
  // Start following by looking at the body.
  if (m_followBody >= 0) m_camera.setTarget(m_scene.pose(m_followBody).position);
  update();
}

void ViewportWidget::setShowFps(bool show) {
  m_showFps = show;
  update();
}

void ViewportWidget::selectBody(int index) {
  if (index < 0 || index >= m_scene.bodyCount()) index = -1;
  if (index == m_selectedBody) return;
  m_selectedBody = index;
  const QString name = index >= 0
                           ? QString::fromStdString(m_scene.description().bodies[static_cast<std::size_t>(index)].name)
                           : QString();
  emit bodySelected(index, name);
  update();
}

std::optional<core::Pose> ViewportWidget::selectedPose() const {
  if (m_selectedBody < 0) return std::nullopt;
  return m_scene.pose(m_selectedBody);
}

QString ViewportWidget::selectedBodyInfo() const {
  if (m_selectedBody < 0) return {};
  const core::Pose& p = m_scene.pose(m_selectedBody);
  // Roll, pitch, yaw about x, y, z (applied z, then y, then x), in degrees.
  const Eigen::Quaternionf& q = p.orientation;
  const float roll = std::atan2(2.0f * (q.w() * q.x() + q.y() * q.z()), 1.0f - 2.0f * (q.x() * q.x() + q.y() * q.y()));
  const float pitch = std::asin(std::clamp(2.0f * (q.w() * q.y() - q.z() * q.x()), -1.0f, 1.0f));
  const float yaw = std::atan2(2.0f * (q.w() * q.z() + q.x() * q.y()), 1.0f - 2.0f * (q.y() * q.y() + q.z() * q.z()));
  const Eigen::Vector3f rpy = Eigen::Vector3f(roll, pitch, yaw) * (180.0f / 3.14159265f);
  return QStringLiteral("%1  pos (%2, %3, %4) m  rpy (%5, %6, %7)°")
      .arg(QString::fromStdString(m_scene.description().bodies[static_cast<std::size_t>(m_selectedBody)].name))
      .arg(p.position.x(), 0, 'f', 3)
      .arg(p.position.y(), 0, 'f', 3)
      .arg(p.position.z(), 0, 'f', 3)
      .arg(rpy.x(), 0, 'f', 1)
      .arg(rpy.y(), 0, 'f', 1)
      .arg(rpy.z(), 0, 'f', 1);
}

void ViewportWidget::setEditMode(bool on) {
  if (on == m_editMode) return;
  // Leaving edit mode drops a running drag (back to its start) and the hover highlight.
  if (!on && m_edit.cancel(m_scene)) m_edit.release();
  m_editMode = on;
  if (m_editGesture) m_dragButton = Qt::NoButton;
  m_editGesture = false;
  setMouseTracking(on);
  update();
}

bool ViewportWidget::editMode() const { return m_editMode; }

void ViewportWidget::setEditTargets(const std::vector<EditTarget>& targets) {
  m_edit.setTargets(targets);
  update();
}

void ViewportWidget::selectEditTarget(int index) {
  m_edit.select(index);
  update();
}

int ViewportWidget::selectedEditTarget() const { return m_edit.selected(); }

void ViewportWidget::setSnapStep(float metres) { m_edit.setSnapStep(metres); }

float ViewportWidget::snapStep() const { return m_edit.snapStep(); }

void ViewportWidget::setHighlightedBodies(const std::vector<int>& bodies) {
  m_highlightedBodies = bodies;
  update();
}

OrbitCamera ViewportWidget::sizedCamera() const {
  // The camera works in widget (logical) pixels, like mouse events.
  OrbitCamera camera = m_camera;
  camera.setViewportSize(width(), height());
  return camera;
}

int ViewportWidget::bodyAt(const QPoint& position) const {
  const OrbitCamera camera = sizedCamera();
  return BodyPicker::pick(m_scene, camera.rayThroughPixel(static_cast<float>(position.x()) + 0.5f,
                                                          static_cast<float>(position.y()) + 0.5f));
}

bool ViewportWidget::screenshot(const QString& path) {
  const QImage image = grabFramebuffer();
  return !image.isNull() && image.save(path, "PNG");
}

void ViewportWidget::initializeGL() {
  // Free GL objects while the context still exists, also when the widget is re-parented.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::releaseGl, Qt::UniqueConnection);
  QString error;
  if (!m_renderer.initialize(&error)) qWarning() << "ViewportWidget: cannot build shaders:" << error;
  m_customMeshesDirty = true;
  m_fpsTimer.start();
}

void ViewportWidget::releaseGl() {
  if (!m_renderer.isInitialized() || !context()) return;
  makeCurrent();
  m_renderer.releaseResources();
  doneCurrent();
}

void ViewportWidget::resizeGL(int width, int height) { m_camera.setViewportSize(width, height); }

void ViewportWidget::paintGL() {
  // Scene first (custom meshes uploaded lazily, inside the context), then the text overlay.
  if (m_customMeshesDirty && m_renderer.isInitialized()) {
    m_renderer.uploadCustomMeshes(m_scene);
    m_customMeshesDirty = false;
  }
  m_camera.setViewportSize(width(), height());
  const qreal ratio = devicePixelRatioF();
  // Selection, warnings and, in edit mode, the selected target and its gizmo.
  ViewportOverlay overlay;
  if (m_selectedBody >= 0) overlay.selectedBodies.push_back(m_selectedBody);
  overlay.highlightedBodies = m_highlightedBodies;
  if (m_editMode) {
    const std::vector<int> bodies = m_edit.selectedBodies();
    overlay.selectedBodies.insert(overlay.selectedBodies.end(), bodies.begin(), bodies.end());
    if (const std::optional<GizmoView> gizmo = m_edit.gizmo(m_camera)) overlay.onTop = EditGizmo::drawItems(*gizmo);
  }
  m_renderer.render(m_scene, m_camera, overlay, static_cast<int>(std::lround(width() * ratio)),
                    static_cast<int>(std::lround(height() * ratio)));
  countFrame();
  if (m_showFps || m_followBody >= 0 || m_push.active()) paintOverlay();
}

void ViewportWidget::countFrame() {
  // Frames per second, updated once a second.
  ++m_framesSinceTick;
  const qint64 elapsed = m_fpsTimer.elapsed();
  if (elapsed >= 1000) {
    m_fps = 1000.0 * m_framesSinceTick / static_cast<double>(elapsed);
    m_framesSinceTick = 0;
    m_fpsTimer.restart();
  }
}

void ViewportWidget::paintOverlay() {
  QPainter painter(this);
  painter.setRenderHint(QPainter::TextAntialiasing);
  painter.setPen(QColor(230, 230, 230));
  int y = 18;
  if (m_showFps) {
    // Nothing to show until the first full second has been measured.
    painter.drawText(8, y, m_fps > 0.0 ? QStringLiteral("%1 FPS").arg(m_fps, 0, 'f', 1) : QStringLiteral("– FPS"));
    y += 18;
  }
  // The push spring: a line from the grabbed point (where the body is now) to the target.
  if (m_push.active() && m_push.body() < static_cast<int>(m_scene.description().bodies.size())) {
    const OrbitCamera camera = sizedCamera();
    const Eigen::Vector2f a = camera.project(m_push.anchorWorld(m_scene.pose(m_push.body())));
    const Eigen::Vector2f b = camera.project(m_push.target());
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(255, 90, 60), 2.0));
    painter.drawLine(QPointF(a.x(), a.y()), QPointF(b.x(), b.y()));
    painter.drawEllipse(QPointF(b.x(), b.y()), 4.0, 4.0);
    painter.setPen(QColor(230, 230, 230));
  }
  if (m_followBody >= 0)
    painter.drawText(
        8, y,
        tr("following %1")
            .arg(QString::fromStdString(m_scene.description().bodies[static_cast<std::size_t>(m_followBody)].name)));
}

void ViewportWidget::setPushEnabled(bool on) {
  if (!on && m_push.active()) {
    m_push.end();
    emit pushReleased();
  }
  m_pushEnabled = on;
  update();
}

void ViewportWidget::setPushSpring(double stiffness, double maxForce) {
  m_pushStiffness = stiffness;
  m_pushMaxForce = maxForce;
}

core::PushSpring ViewportWidget::currentPush() const {
  if (!m_push.active()) return {.body = -1};
  return {.body = m_push.body(),
          .localAnchor = m_push.localAnchor(),
          .target = m_push.target(),
          .stiffness = m_pushStiffness,
          .maxForce = m_pushMaxForce};
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
  // Other buttons are ignored while an edit drag or a push holds the left one.
  event->accept();
  if (m_editGesture || m_push.active()) return;
  // Ctrl+left on a body starts a push (outside edit mode, when enabled).
  if (m_pushEnabled && !m_editMode && event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier) &&
      m_push.begin(m_scene, sizedCamera(), editPixel(event->position()))) {
    emit pushMoved(currentPush());
    update();
    return;
  }
  m_dragButton = event->button();
  m_pressPosition = m_lastPosition = event->position().toPoint();
  m_dragged = false;
  m_pressHitTarget = false;
  // In edit mode a left press goes to the controller first; what it does not take moves the camera.
  if (m_editMode && m_dragButton == Qt::LeftButton) {
    const ViewportEditController::Press press = m_edit.press(editPixel(event->position()), sizedCamera(), m_scene);
    m_editGesture = press == ViewportEditController::Press::Grabbed;
    m_pressHitTarget = press != ViewportEditController::Press::None;
    update();
  }
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  if (m_push.active()) {
    if (m_push.move(sizedCamera(), editPixel(event->position()))) emit pushMoved(currentPush());
    update();
    event->accept();
    return;
  }
  if (m_editGesture) {
    if (m_edit.move(editPixel(event->position()), shift, sizedCamera(), m_scene)) update();
    event->accept();
    return;
  }
  if (m_dragButton == Qt::NoButton) {
    // Hovering in edit mode highlights the gizmo handle under the cursor.
    if (m_editMode && m_edit.hover(editPixel(event->position()), sizedCamera())) update();
    return;
  }
  const QPoint position = event->position().toPoint();
  const QPoint delta = position - m_lastPosition;
  m_lastPosition = position;
  if ((position - m_pressPosition).manhattanLength() > kClickSlop) m_dragged = true;
  if (!m_dragged) return;
  // The button (and shift) chooses the camera motion.
  if (m_dragButton == Qt::MiddleButton || (m_dragButton == Qt::LeftButton && shift))
    m_camera.pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
  else if (m_dragButton == Qt::LeftButton)
    m_camera.orbit(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
  else if (m_dragButton == Qt::RightButton)
    m_camera.zoom(-static_cast<float>(delta.y()) * kZoomStepsPerPixel);
  update();
  event->accept();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
  // A push ends with the left button.
  if (m_push.active()) {
    if (event->button() == Qt::LeftButton) {
      m_push.end();
      emit pushReleased();
      update();
    }
    event->accept();
    return;
  }
  // An edit drag ends with its button.
  if (m_editGesture) {
    if (event->button() == m_dragButton) {
      m_editGesture = false;
      m_dragButton = Qt::NoButton;
      m_edit.release();
      update();
    }
    event->accept();
    return;
  }
  // A left click without dragging picks (in edit mode: a click on empty space clears the edit selection).
  if (event->button() == m_dragButton && m_dragButton == Qt::LeftButton && !m_dragged) {
    if (!m_editMode)
      selectBody(bodyAt(event->position().toPoint()));
    else if (!m_pressHitTarget)
      m_edit.clickEmpty();
    update();
  }
  if (event->button() == m_dragButton) m_dragButton = Qt::NoButton;
  event->accept();
}

void ViewportWidget::leaveEvent(QEvent* event) {
  // A handle stays highlighted only while the cursor is over it.
  if (m_edit.clearHover()) update();
  QOpenGLWidget::leaveEvent(event);
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
  m_camera.zoom(static_cast<float>(event->angleDelta().y()) / 120.0f);
  update();
  event->accept();
}

void ViewportWidget::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_R:
      resetView();
      break;
    case Qt::Key_F:
      setFollowBody(m_followBody >= 0 ? -1 : m_selectedBody);
      break;
    case Qt::Key_Escape:
      // Escape cancels an edit drag; otherwise it is not ours.
      if (m_editMode && m_edit.cancel(m_scene)) {
        update();
        break;
      }
      QOpenGLWidget::keyPressEvent(event);
      return;
    default:
      QOpenGLWidget::keyPressEvent(event);
      return;
  }
  event->accept();
}

}  // namespace dojo::widgets
