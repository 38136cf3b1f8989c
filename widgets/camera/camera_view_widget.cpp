#include "widgets/camera/camera_view_widget.h"

#include <QPainter>
#include <QStringList>

#include "widgets/camera/camera_images.h"

namespace dojo::widgets {
namespace {

// Layout in pixels: margins, the name line, gaps between images, the legend bar.
constexpr int kMargin = 6;
constexpr int kLabelHeight = 16;
constexpr int kGap = 6;
constexpr int kLegendHeight = 8;
constexpr int kLegendLabelHeight = 14;

}  // namespace

CameraViewWidget::CameraViewWidget(QWidget* parent) : QWidget(parent), m_emptyText(tr("This scene has no cameras.")) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  m_legend = depthLegend(256, 1);
}

void CameraViewWidget::setFrames(const std::vector<core::CameraFrame>& frames) {
  // Convert once here; painting only scales the images.
  m_rows.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const core::CameraFrame& f = frames[i];
    Row& row = m_rows[i];
    row.name = QString::fromStdString(f.name);
    row.range = tr("%1 m").arg(static_cast<double>(f.nearPlane), 0, 'g', 3) + QStringLiteral("|") +
                tr("%1 m").arg(static_cast<double>(f.farPlane), 0, 'g', 3);
    row.depth = depthImage(f);
    row.rgb = rgbImage(f);
    row.mask = maskImage(f);
  }
  ++m_framesShown;
  update();
}

void CameraViewWidget::clear() {
  m_rows.clear();
  update();
}

void CameraViewWidget::setEmptyText(const QString& text) {
  m_emptyText = text;
  update();
}

QSize CameraViewWidget::sizeHint() const {
  return {3 * 160 + 4 * kGap, std::max(1, cameraCount()) * (120 + kLabelHeight + kLegendHeight + kLegendLabelHeight)};
}

QSize CameraViewWidget::minimumSizeHint() const { return {160, 80}; }

void CameraViewWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  if (m_rows.empty()) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(rect(), Qt::AlignCenter, m_emptyText);
    return;
  }

  // Rows of equal height; in each, the images of one camera share a height and keep their aspect.
  const int rowHeight = (height() - kMargin) / static_cast<int>(m_rows.size());
  for (std::size_t r = 0; r < m_rows.size(); ++r) {
    const Row& row = m_rows[r];
    const int top = kMargin + static_cast<int>(r) * rowHeight;
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(QRect(kMargin, top, width() - 2 * kMargin, kLabelHeight), Qt::AlignLeft | Qt::AlignVCenter,
                     row.name);
    const QImage* images[] = {&row.depth, &row.rgb, &row.mask};
    int count = 0;
    QSize source;
    for (const QImage* image : images)
      if (!image->isNull()) {
        ++count;
        source = image->size();
      }
    if (count == 0 || source.isEmpty()) continue;
    const int available = rowHeight - kLabelHeight - kLegendHeight - kLegendLabelHeight - kGap;
    const int widthEach = (width() - 2 * kMargin - (count - 1) * kGap) / count;
    const QSize shown = source.scaled(std::max(1, widthEach), std::max(1, available), Qt::KeepAspectRatio);
    int x = kMargin;
    const int y = top + kLabelHeight;
    for (const QImage* image : images) {
      if (image->isNull()) continue;
      // Nearest-neighbour scaling keeps the pixels of small cameras visible.
      painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
      painter.drawImage(QRect(QPoint(x, y), shown), *image);
      if (image == &row.depth) {
        // The legend under the depth image: the colour map, near at the left, far at the right.
        const QRect bar(x, y + shown.height() + 2, shown.width(), kLegendHeight);
        painter.drawImage(bar, m_legend);
        const QStringList ends = row.range.split('|');
        painter.setPen(palette().color(QPalette::WindowText));
        const QRect labels(x, bar.bottom() + 1, shown.width(), kLegendLabelHeight);
        painter.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, ends.value(0));
        painter.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, ends.value(1));
      }
      x += shown.width() + kGap;
    }
  }
}

}  // namespace dojo::widgets
