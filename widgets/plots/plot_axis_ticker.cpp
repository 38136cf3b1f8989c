#include "widgets/plots/plot_axis_ticker.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

QString formatSiNumber(double value) {
  if (!std::isfinite(value)) return QString::number(value);
  // Plain below a thousand (ticks near zero print as 0); else the smallest suffix that keeps the
  // scaled value under 1000 after rounding to three digits (999,999 → "1M", not "1e+03k").
  const double magnitude = std::abs(value);
  if (magnitude < 1e-12) return QStringLiteral("0");
  if (magnitude < 999.5) return QString::number(value, 'g', 4);
  struct Unit {
    double scale;
    const char* suffix;
  };
  static constexpr Unit kUnits[] = {{1e3, "k"}, {1e6, "M"}, {1e9, "G"}, {1e12, "T"}};
  for (const Unit& unit : kUnits)
    if (magnitude / unit.scale < 999.5 || unit.scale == 1e12)
      return QString::number(value / unit.scale, 'g', 3) + QLatin1String(unit.suffix);
  return QString::number(value, 'g', 3);
}

int tickCountForWidth(int axisPixels, int labelPixels) {
  // Each tick takes its label plus an equal gap; QCustomPlot may place a tick more or less.
  const int perTick = std::max(2 * std::max(labelPixels, 1), 24);
  return std::clamp(axisPixels / perTick, 2, 10);
}

PlotAxisTicker::PlotAxisTicker() {
  setTickStepStrategy(QCPAxisTicker::tssMeetTickCount);
  setTickCount(5);
}

QString PlotAxisTicker::getTickLabel(double tick, const QLocale& locale, QChar formatChar, int precision) {
  if (!m_siLabels) return QCPAxisTicker::getTickLabel(tick, locale, formatChar, precision);
  return formatSiNumber(tick);
}

}  // namespace dojo::widgets
