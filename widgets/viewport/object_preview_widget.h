#pragma once
// ObjectPreviewWidget: one object (any list of BodyVisuals: a generated grasp object, a compound
// body of a scene file, a mesh) drawn alone in a viewport, framed to fit, for looking at it from
// every side before it is used in a scene.

#include <vector>

#include <QDialog>
#include <QString>
#include <QWidget>

#include "core/base/render_description.h"

class QLabel;

namespace dojo::widgets {

class ViewportWidget;

/// The bounding sphere of `visuals` placed at `poses` (identity where missing): centre and radius (m).
struct PreviewBounds {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float radius = 0.0f;
};
PreviewBounds previewBounds(const std::vector<core::BodyVisual>& visuals, const std::vector<core::Pose>& poses = {});

/// A viewport showing the visuals given to setObject(), the orbit camera centred on them at a
/// distance that fits them (drag to turn, wheel to zoom), and a line with the name and size.
class ObjectPreviewWidget : public QWidget {
  Q_OBJECT

 public:
  explicit ObjectPreviewWidget(QWidget* parent = nullptr);

  /// Shows `visuals` at `poses` (parallel to visuals; missing ones are the identity, so the body
  /// frame is the world frame) under the title `name`.
  void setObject(const std::vector<core::BodyVisual>& visuals, const QString& name,
                 const std::vector<core::Pose>& poses = {});
  /// What is shown, as a render description (camera target and distance framing the object).
  const core::RenderDescription& description() const { return m_description; }
  /// The info line ("mug — 3 pieces, 0.12 × 0.08 × 0.10 m").
  QString infoText() const;
  /// The viewport.
  ViewportWidget* viewport() const { return m_viewport; }

 private:
  ViewportWidget* m_viewport = nullptr;
  QLabel* m_info = nullptr;
  core::RenderDescription m_description;
};

/// A non-modal dialog around an ObjectPreviewWidget, deleted when closed; returns it shown.
QDialog* showObjectPreview(QWidget* parent, const std::vector<core::BodyVisual>& visuals, const QString& name);

}  // namespace dojo::widgets
