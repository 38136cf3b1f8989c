#pragma once
// CameraViewWidget: what a scene's cameras see — per camera its depth (colour-mapped, with a
// near..far legend), RGB and mask images side by side — for the studio's camera dock and the
// replay player.

#include <vector>

#include <QImage>
#include <QString>
#include <QWidget>

#include "core/base/camera_frame.h"

namespace dojo::widgets {

/// Paints the last frames given to setFrames(): one row per camera (its name, then depth with a
/// legend bar labelled with the near and far planes in metres, RGB and mask, each scaled to the
/// row's height with square pixels); a short note when there are no frames. GUI thread only.
class CameraViewWidget : public QWidget {
  Q_OBJECT

 public:
  explicit CameraViewWidget(QWidget* parent = nullptr);

  /// Shows `frames` (converted to images at once; the frames themselves are not kept).
  void setFrames(const std::vector<core::CameraFrame>& frames);
  /// Shows nothing (the note).
  void clear();
  /// Cameras shown.
  int cameraCount() const { return static_cast<int>(m_rows.size()); }
  /// Frames received since construction (for tests and the dock's rate).
  long long framesShown() const { return m_framesShown; }
  /// The text shown without frames.
  void setEmptyText(const QString& text);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  // One camera's pictures and labels.
  struct Row {
    QString name;
    QString range;
    QImage depth, rgb, mask;
  };
  std::vector<Row> m_rows;
  QImage m_legend;
  QString m_emptyText;
  long long m_framesShown = 0;
};

}  // namespace dojo::widgets
