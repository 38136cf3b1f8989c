#pragma once

#include <QString>

#include "widgets/plots/metric_series.h"

namespace dojo::widgets {

/// View settings a PlotPanel shares between all its plots.
struct PlotSettings {
  double smoothing = 0.6;              ///< Debiased EMA weight in [0, 0.999]; 0 draws the raw trace only.
  XAxisMode xMode = XAxisMode::Steps;  ///< Unit of the horizontal axis.
  bool logY = false;                   ///< Logarithmic vertical axis (non-positive values are not drawn).

  /// Field-wise equality.
  friend bool operator==(const PlotSettings&, const PlotSettings&) = default;
};

/// Largest smoothing weight the controls offer.
inline constexpr double kMaxSmoothing = 0.999;

/// Axis title for an x mode, e.g. "Wall time (s)".
QString xAxisModeTitle(XAxisMode mode);

/// Stable short name of an x mode as used in CSV and settings: "step", "episode", "wall_time".
QString xAxisModeName(XAxisMode mode);

}  // namespace dojo::widgets
