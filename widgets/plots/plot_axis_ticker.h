#pragma once
// PlotAxisTicker: x-axis ticks thinned to the axis width, with SI-suffixed labels (20k, 1.5M).

#include <qcustomplot.h>

#include <QString>

namespace dojo::widgets {

/// `value` with an SI suffix once it reaches a thousand: 950 → "950", 20000 → "20k",
/// 1500000 → "1.5M", 999999 → "1M", 2.5e9 → "2.5G"; at most three significant digits after
/// scaling, so tick labels stay short. Smaller values print with up to four significant digits.
QString formatSiNumber(double value);

/// How many ticks fit on an axis `axisPixels` wide when each label needs `labelPixels` plus an
/// equal gap: in [2, 10], so even a tiny axis keeps both ends labelled.
int tickCountForWidth(int axisPixels, int labelPixels);

/// A QCPAxisTicker whose labels may carry SI suffixes (for steps and episodes) and whose tick
/// count the plot sets from the axis width before each replot; its steps stay close to that count
/// (tssMeetTickCount: 1, 1.5, 2, 2.5, 3, 4, 5, ... × 10^n), so labels never run together.
class PlotAxisTicker : public QCPAxisTicker {
 public:
  /// Creates a ticker with SI labels on and 5 ticks until the first layout.
  PlotAxisTicker();

  /// Whether labels use SI suffixes (true for steps and episodes, false for seconds).
  void setSiLabels(bool on) { m_siLabels = on; }
  /// True when labels use SI suffixes.
  bool siLabels() const { return m_siLabels; }

 protected:
  /// The tick's label: formatSiNumber with SI labels on, else QCPAxisTicker's own.
  QString getTickLabel(double tick, const QLocale& locale, QChar formatChar, int precision) override;

 private:
  bool m_siLabels = true;
};

}  // namespace dojo::widgets
