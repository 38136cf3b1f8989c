#include "widgets/viewport/object_preview_widget.h"

#include <algorithm>

#include <QLabel>
#include <QVBoxLayout>

#include "widgets/viewport/viewport_widget.h"

namespace dojo::widgets {
namespace {

// The half-extents of a visual's shape in its own frame (a box around it).
Eigen::Vector3f halfExtents(const core::BodyVisual& v) {
  using Shape = core::BodyVisual::Shape;
  switch (v.shape) {
    case Shape::Box:
      return v.size / 2.0f;
    case Shape::Sphere:
      return Eigen::Vector3f::Constant(v.size.x());
    case Shape::Cylinder:
      return {v.size.x(), v.size.x(), v.size.y() / 2.0f};
    case Shape::Capsule:
      return {v.size.x(), v.size.x(), v.size.y() / 2.0f + v.size.x()};
    case Shape::Plane:
      return {v.size.x() / 2.0f, v.size.y() / 2.0f, 0.0f};
    case Shape::Mesh:
      break;
  }
  return Eigen::Vector3f::Zero();
}

// Corners of the visual's bounds in the world: the mesh's vertices, else its box's eight corners.
void addCorners(const core::BodyVisual& v, const core::Pose& pose, Eigen::AlignedBox3f& box) {
  if (v.shape == core::BodyVisual::Shape::Mesh) {
    for (Eigen::Index i = 0; i < v.meshVertices.cols(); ++i)
      box.extend(pose.position + pose.orientation * v.meshVertices.col(i));
    return;
  }
  const Eigen::Vector3f h = halfExtents(v);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3f corner((c & 1 ? 1.0f : -1.0f) * h.x(), (c & 2 ? 1.0f : -1.0f) * h.y(),
                                 (c & 4 ? 1.0f : -1.0f) * h.z());
    box.extend(pose.position + pose.orientation * corner);
  }
}

Eigen::AlignedBox3f boundsOf(const std::vector<core::BodyVisual>& visuals, const std::vector<core::Pose>& poses) {
  Eigen::AlignedBox3f box;
  for (std::size_t i = 0; i < visuals.size(); ++i)
    addCorners(visuals[i], i < poses.size() ? poses[i] : core::Pose{}, box);
  return box;
}

}  // namespace

PreviewBounds previewBounds(const std::vector<core::BodyVisual>& visuals, const std::vector<core::Pose>& poses) {
  const Eigen::AlignedBox3f box = boundsOf(visuals, poses);
  if (box.isEmpty()) return {};
  return {box.center(), box.diagonal().norm() / 2.0f};
}

ObjectPreviewWidget::ObjectPreviewWidget(QWidget* parent) : QWidget(parent) {
  m_viewport = new ViewportWidget(this);
  m_info = new QLabel(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_viewport, 1);
  layout->addWidget(m_info);
}

void ObjectPreviewWidget::setObject(const std::vector<core::BodyVisual>& visuals, const QString& name,
                                    const std::vector<core::Pose>& poses) {
  // The object alone, framed: the camera looks at its bounds' centre from 2.5 radii away.
  m_description = {};
  m_description.bodies = visuals;
  const PreviewBounds bounds = previewBounds(visuals, poses);
  m_description.cameraTarget = bounds.centre;
  m_description.cameraDistance = std::max(0.05f, 2.5f * bounds.radius);
  core::PoseSnapshot snapshot;
  snapshot.poses.resize(visuals.size());
  for (std::size_t i = 0; i < visuals.size() && i < poses.size(); ++i) snapshot.poses[i] = poses[i];
  m_viewport->setRenderDescription(m_description);
  m_viewport->setPoses(snapshot);
  m_viewport->resetView();

  // The info line: name, piece count and the bounding box's size.
  const Eigen::AlignedBox3f box = boundsOf(visuals, poses);
  const Eigen::Vector3f size = box.isEmpty() ? Eigen::Vector3f(Eigen::Vector3f::Zero()) : Eigen::Vector3f(box.sizes());
  m_info->setText(tr("%1 — %n piece(s), %2 × %3 × %4 m", nullptr, static_cast<int>(visuals.size()))
                      .arg(name)
                      .arg(static_cast<double>(size.x()), 0, 'f', 3)
                      .arg(static_cast<double>(size.y()), 0, 'f', 3)
                      .arg(static_cast<double>(size.z()), 0, 'f', 3));
}

QString ObjectPreviewWidget::infoText() const { return m_info->text(); }

QDialog* showObjectPreview(QWidget* parent, const std::vector<core::BodyVisual>& visuals, const QString& name) {
  auto* dialog = new QDialog(parent);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(QObject::tr("Object preview — %1").arg(name));
  auto* preview = new ObjectPreviewWidget(dialog);
  auto* layout = new QVBoxLayout(dialog);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(preview);
  preview->setObject(visuals, name);
  dialog->resize(480, 420);
  dialog->show();
  return dialog;
}

}  // namespace dojo::widgets
