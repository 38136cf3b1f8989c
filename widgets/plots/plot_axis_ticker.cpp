#include "widgets/plots/plot_axis_ticker.h"

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

QString formatSiNumber(double value) {
  if (!std::isfinite(value)) return QString::number(value);
  // The largest suffix whose unit the value reaches; ticks near zero print as 0.
  struct Unit {
    double scale;
    const char* suffix;
  };
  static constexpr Unit kUnits[] = {{1e12, "T"}, {1e9, "G"}, {1e6, "M"}, {1e3, "k"}};
  const double magnitude = std::abs(value);
  for (const Unit& unit : kUnits)
    if (magnitude >= unit.scale) return QString::number(value / unit.scale, 'g', 3) + QLatin1String(unit.suffix);
  if (magnitude < 1e-12) return QStringLiteral("0");
  return QString::number(value, 'g', 4);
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
