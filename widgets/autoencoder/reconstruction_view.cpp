// Layout: cells of (2 images + gap) × (image + caption line); the image side is the largest that
// lets every pair fit in the widget, at least 48 px, at most 6× the image's own size.
#include "widgets/autoencoder/reconstruction_view.h"

#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

QImage greyImage(const Eigen::VectorXf& values, int width, int height, float low, float high) {
  QImage image(width, height, QImage::Format_Grayscale8);
  const float range = high > low ? high - low : 1.0f;
  for (int y = 0; y < height; ++y) {
    uchar* line = image.scanLine(y);
    for (int x = 0; x < width; ++x) {
      const float v = (values[y * width + x] - low) / range;
      line[x] = static_cast<uchar>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    }
  }
  return image;
}

ReconstructionView::ReconstructionView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(200, 120);
  m_placeholder = tr("Open an autoencoder run and a dataset to see images beside their reconstructions.");
}

void ReconstructionView::setPairs(std::vector<ImagePair> pairs) {
  m_pairs = std::move(pairs);
  update();
}

void ReconstructionView::setPlaceholder(const QString& text) {
  m_placeholder = text;
  update();
}

void ReconstructionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  if (m_pairs.empty()) {
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, m_placeholder);
    return;
  }
  // The largest image side at which all pairs fit.
  const int text = fontMetrics().height();
  const int gap = 6, margin = 8;
  const int count = static_cast<int>(m_pairs.size());
  const int native = std::max(m_pairs.front().width, m_pairs.front().height);
  int side = std::min(6 * native, 48);
  for (int s = 6 * native; s >= 48; --s) {
    const int cellW = 2 * s + 3 * gap, cellH = s + text + 2 * gap;
    const int columns = std::max(1, (width() - 2 * margin) / cellW);
    const int rows = (count + columns - 1) / columns;
    if (rows * cellH + text + margin <= height()) {
      side = s;
      break;
    }
  }
  const int cellW = 2 * side + 3 * gap, cellH = side + text + 2 * gap;
  const int columns = std::max(1, (width() - 2 * margin) / cellW);

  // Column titles, then every pair with its caption.
  painter.setPen(palette().text().color());
  for (int c = 0; c < std::min(columns, count); ++c) {
    const int x = margin + c * cellW;
    painter.drawText(QRect(x, margin, side, text), Qt::AlignCenter, tr("input"));
    painter.drawText(QRect(x + side + gap, margin, side, text), Qt::AlignCenter, tr("reconstruction"));
  }
  for (int i = 0; i < count; ++i) {
    const ImagePair& pair = m_pairs[static_cast<std::size_t>(i)];
    const int x = margin + (i % columns) * cellW, y = margin + text + (i / columns) * cellH;
    const float low = pair.input.minCoeff(), high = pair.input.maxCoeff();
    painter.drawImage(QRect(x, y, side, side), greyImage(pair.input, pair.width, pair.height, low, high));
    painter.drawImage(QRect(x + side + gap, y, side, side), greyImage(pair.output, pair.width, pair.height, low, high));
    painter.drawText(QRect(x, y + side, 2 * side + gap, text + gap), Qt::AlignCenter, pair.caption);
  }
}

}  // namespace dojo::widgets
