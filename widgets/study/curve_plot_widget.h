#pragma once
// CurvePlotWidget: a few named curves, each optionally with a shaded band, over one x axis.

#include <QString>
#include <QWidget>

#include <vector>

#include "widgets/plots/plot_export.h"

class QCustomPlot;

namespace dojo::widgets {

/// One curve: points (x, y) and, when lo/hi are as long as y, a shaded band from lo to hi.
struct CurveData {
  QString name;            ///< Legend entry and CSV `curve` column.
  std::vector<double> x;   ///< Ascending x values.
  std::vector<double> y;   ///< One value per x; NaN entries are gaps.
  std::vector<double> lo;  ///< Lower edge of the band (empty: no band).
  std::vector<double> hi;  ///< Upper edge of the band (empty: no band).
};

/// A QCustomPlot chart of precomputed curves (study means with their ± spread band, steps-to-goal
/// medians) with a legend and optional vertical marker lines; drag pans, the wheel zooms, a
/// double-click fits the data. Exports the image via saveCustomPlotImage and the data as CSV.
class CurvePlotWidget : public QWidget {
  Q_OBJECT

 public:
  explicit CurvePlotWidget(QWidget* parent = nullptr);

  /// Replaces the curves (colours from defaultRunColour in order) and fits the axes.
  void setCurves(const std::vector<CurveData>& curves);
  /// The curves shown.
  const std::vector<CurveData>& curves() const { return m_curves; }
  /// Draws dashed vertical lines at these x values (task boundaries); empty removes them.
  void setVerticalLines(const std::vector<double>& xs);
  /// Number of vertical lines drawn.
  int verticalLineCount() const { return static_cast<int>(m_lines.size()); }
  /// Sets the axis titles.
  void setAxisLabels(const QString& x, const QString& y);
  /// Switches the y axis between linear and logarithmic.
  void setLogY(bool on);
  /// Text shown in the middle of an empty plot ("select a cell", ...).
  void setPlaceholder(const QString& text);
  /// Fits both axes to the data.
  void fitAxes();
  /// The chart, for tests and embedding.
  QCustomPlot* customPlot() const { return m_plot; }

  /// CSV of the curves: header `curve,x,y,lo,hi`, one row per point (empty lo/hi without a band).
  QString csvText() const;
  /// Writes csvText() atomically; false with *error naming the file on failure.
  bool saveCsv(const QString& path, QString* error = nullptr) const;
  /// Writes the chart as PNG, PDF or SVG of width × height pixels.
  bool saveImage(const QString& path, ImageFormat format, int width = 900, int height = 560, QString* error = nullptr);
  /// Asks for a file name and writes the image or CSV by its suffix (.png, .pdf, .svg, .csv).
  void exportInteractively();

 private:
  void rebuild();

  QCustomPlot* m_plot = nullptr;
  std::vector<CurveData> m_curves;
  std::vector<double> m_lines;
  QString m_placeholder;
  bool m_logY = false;
};

}  // namespace dojo::widgets
