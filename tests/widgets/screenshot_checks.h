#pragma once
// Content checks for the screenshot tests: a grabbed region is not blank (enough colours, enough
// pixels off the background) and a plot has drawn its curves (pixels of each run's colour inside
// the axis rect). Each check returns an empty string when it passes, else what it found, so a
// test writes QVERIFY2(check.isEmpty(), qPrintable(check)) and screenshot_checks_test.cpp can
// show that every check fails on a blank image.

#include <qcustomplot.h>

#include <algorithm>
#include <unordered_map>

#include <QColor>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QRect>
#include <QString>
#include <QWidget>

#include "widgets/plots/plot_widget.h"

namespace dojo::widgets_test {

/// What a region of an image holds.
struct ImageContent {
  int distinctColours = 0;           ///< Colours after quantizing each channel to 5 bits.
  double offBackgroundFraction = 0;  ///< Share of pixels that differ clearly from the commonest colour.
  QColor background;                 ///< The commonest (quantized) colour.
};

/// The region `widget` covers in an image grabbed from `window` (an ancestor, or the widget
/// itself), in image pixels (device pixel ratio applied).
inline QRect regionIn(const QImage& image, const QWidget* widget, const QWidget* window) {
  const QPoint topLeft = widget == window ? QPoint(0, 0) : widget->mapTo(window, QPoint(0, 0));
  const double dpr = image.devicePixelRatio();
  return QRect(QPoint(qRound(topLeft.x() * dpr), qRound(topLeft.y() * dpr)),
               QSize(qRound(widget->width() * dpr), qRound(widget->height() * dpr)))
      .intersected(image.rect());
}

/// The part of `widget` not clipped away by its ancestors up to `window` (scroll areas, docks), in
/// `window` coordinates; empty when the widget or an ancestor is hidden.
inline QRect visibleRectIn(const QWidget* widget, const QWidget* window) {
  if (!widget->isVisible()) return {};
  QRect visible(widget->mapTo(window, QPoint(0, 0)), widget->size());
  for (const QWidget* p = widget->parentWidget(); p && p != window; p = p->parentWidget())
    visible &= QRect(p->mapTo(window, QPoint(0, 0)), p->size());
  return visible & window->rect();
}

/// True when the whole axis rect of `plot` shows in `window` (not scrolled away or covered).
inline bool plotDataVisibleIn(const widgets::PlotWidget& plot, const QWidget* window) {
  QCustomPlot* qcp = plot.customPlot();
  const QRect axis = qcp->axisRect()->rect().translated(qcp->mapTo(window, QPoint(0, 0)));
  return !axis.isEmpty() && visibleRectIn(qcp, window).contains(axis);
}

/// True when two colours differ by more than `tolerance` in some channel.
inline bool coloursDiffer(QRgb a, QRgb b, int tolerance) {
  return std::abs(qRed(a) - qRed(b)) > tolerance || std::abs(qGreen(a) - qGreen(b)) > tolerance ||
         std::abs(qBlue(a) - qBlue(b)) > tolerance;
}

/// Counts the colours of `region` and how much of it is not background.
inline ImageContent imageContent(const QImage& source, QRect region) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  region = region.intersected(image.rect());
  ImageContent content;
  if (region.isEmpty()) return content;

  // A histogram of 5-bit-per-channel colours; the commonest bin is the background.
  std::unordered_map<QRgb, long long> histogram;
  const auto quantize = [](QRgb c) { return qRgb(qRed(c) & 0xf8, qGreen(c) & 0xf8, qBlue(c) & 0xf8); };
  for (int y = region.top(); y <= region.bottom(); ++y)
    for (int x = region.left(); x <= region.right(); ++x) ++histogram[quantize(image.pixel(x, y))];
  const auto commonest =
      std::max_element(histogram.begin(), histogram.end(), [](auto& a, auto& b) { return a.second < b.second; });
  content.distinctColours = static_cast<int>(histogram.size());
  content.background = QColor(commonest->first);

  // Pixels more than a small tolerance away from the background.
  long long off = 0;
  for (int y = region.top(); y <= region.bottom(); ++y)
    for (int x = region.left(); x <= region.right(); ++x) off += coloursDiffer(image.pixel(x, y), commonest->first, 24);
  content.offBackgroundFraction = static_cast<double>(off) / (static_cast<double>(region.width()) * region.height());
  return content;
}

/// Passes when `region` of `image` has at least `minColours` colours and at least
/// `minOffBackground` (0..1) of its pixels off the background colour.
inline QString checkNotBlank(const QImage& image, QRect region, int minColours = 24, double minOffBackground = 0.05) {
  const ImageContent c = imageContent(image, region);
  if (c.distinctColours >= minColours && c.offBackgroundFraction >= minOffBackground) return {};
  return QStringLiteral("region %1,%2 %3x%4 looks blank: %5 colours (want %6), %7% off the background %8 (want %9%)")
      .arg(region.x())
      .arg(region.y())
      .arg(region.width())
      .arg(region.height())
      .arg(c.distinctColours)
      .arg(minColours)
      .arg(100.0 * c.offBackgroundFraction, 0, 'f', 1)
      .arg(c.background.name())
      .arg(100.0 * minOffBackground, 0, 'f', 1);
}

/// The number of pixels of `region` within `tolerance` of `colour` in every channel.
inline int countColourPixels(const QImage& source, QRect region, const QColor& colour, int tolerance = 48) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  region = region.intersected(image.rect());
  int count = 0;
  for (int y = region.top(); y <= region.bottom(); ++y)
    for (int x = region.left(); x <= region.right(); ++x)
      count += !coloursDiffer(image.pixel(x, y), colour.rgb(), tolerance);
  return count;
}

/// Passes when at least `minPixels` pixels of `colour` lie inside `dataRegion` (a curve was drawn).
inline QString checkCurveDrawn(const QImage& image, QRect dataRegion, const QColor& colour, int minPixels = 40) {
  const int pixels = countColourPixels(image, dataRegion, colour);
  if (pixels >= minPixels) return {};
  return QStringLiteral("only %1 pixels of %2 inside the data area %3,%4 %5x%6 (want %7)")
      .arg(pixels)
      .arg(colour.name())
      .arg(dataRegion.x())
      .arg(dataRegion.y())
      .arg(dataRegion.width())
      .arg(dataRegion.height())
      .arg(minPixels);
}

/// Passes when `plot` (inside `window`, grabbed as `image`) has data in each visible run's curve
/// and that curve's colour covers at least `minPixels` pixels of its axis rect.
inline QString checkPlotCurves(const widgets::PlotWidget& plot, const QImage& image, const QWidget* window,
                               int minPixels = 40) {
  QCustomPlot* qcp = plot.customPlot();
  const QRect axis = qcp->axisRect()->rect();
  const QRect chart = regionIn(image, qcp, window);
  const double dpr = image.devicePixelRatio();
  // The axis rect in image pixels, one pixel in from its frame.
  const QRect data = QRect(chart.topLeft() + QPoint(qRound(axis.left() * dpr), qRound(axis.top() * dpr)),
                           QSize(qRound(axis.width() * dpr), qRound(axis.height() * dpr)))
                         .adjusted(1, 1, -1, -1);
  QStringList problems;
  int curves = 0;
  for (int i = 0; i < qcp->graphCount(); ++i) {
    // The smoothed traces carry the run's name and its full colour; the faded raw ones neither.
    QCPGraph* graph = qcp->graph(i);
    if (!graph->visible() || graph->name().isEmpty() || graph->pen().color().alpha() < 255) continue;
    ++curves;
    if (graph->dataCount() == 0) {
      problems << QStringLiteral("%1: the curve of %2 has no data").arg(plot.metricKey(), graph->name());
      continue;
    }
    const QString drawn = checkCurveDrawn(image, data, graph->pen().color(), minPixels);
    if (!drawn.isEmpty()) problems << plot.metricKey() + " / " + graph->name() + ": " + drawn;
  }
  if (curves == 0) problems << plot.metricKey() + QStringLiteral(": no visible curve");
  return problems.join('\n');
}

/// Saves `image` to `path` and reads it back; passes when the file holds the same size of image.
inline QString saveScreenshot(const QImage& image, const QString& path) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  if (!image.save(path)) return QStringLiteral("cannot write ") + path;
  const QImage back(path);
  if (back.size() != image.size())
    return QStringLiteral("%1 reads back as %2x%3").arg(path).arg(back.width()).arg(back.height());
  return {};
}

}  // namespace dojo::widgets_test
