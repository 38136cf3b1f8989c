#pragma once

#include <QPointer>
#include <QSharedPointer>
#include <QStringList>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "widgets/plots/plot_export.h"
#include "widgets/plots/plot_settings.h"

class QCustomPlot;
class QCPItemText;
class QCPItemTracer;
class QMouseEvent;

namespace dojo::widgets {

class MetricSeriesModel;
class PlotAxisTicker;
class PlotControlsWidget;

/// What the hover read-out shows for the point nearest the cursor.
struct PlotReadout {
  QString runId;          ///< Run the point belongs to.
  QString runName;        ///< Display name of that run.
  double step = 0.0;      ///< Env steps at the point.
  double episode = 0.0;   ///< Episodes at the point.
  double wallTime = 0.0;  ///< Seconds since the run started.
  double raw = 0.0;       ///< Logged value.
  double smoothed = 0.0;  ///< Debiased EMA at the point with the current smoothing.
};

/// One QCustomPlot chart of one metric key over every visible run of a MetricSeriesModel.
///
/// Each run is drawn twice: a faded raw trace behind a smoothed one (debiased EMA). Only a
/// per-pixel-column min/max envelope of the visible range reaches QCustomPlot, so millions of
/// points draw as fast as a few thousand; appends extend the EMA and min/max trees incrementally.
/// Drag pans, the wheel zooms, a double-click resets to the full data and follows new points again.
class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  /// Creates the plot of `key` over the runs of `model` (which must outlive the widget).
  PlotWidget(MetricSeriesModel* model, const QString& key, QWidget* parent = nullptr);
  ~PlotWidget() override;

  /// The metric key this plot shows.
  QString metricKey() const { return m_key; }
  /// The current view settings.
  PlotSettings settings() const { return m_settings; }
  /// Applies smoothing, x mode and log scale at once.
  void setSettings(const PlotSettings& settings);
  /// Sets the debiased EMA weight in [0, 0.999].
  void setSmoothing(double weight);
  /// Switches the horizontal axis between steps, episodes and wall time.
  void setXAxisMode(XAxisMode mode);
  /// Switches the vertical axis between linear and logarithmic.
  void setLogScale(bool on);
  /// Shows or hides the plot's own settings row (a PlotPanel hides it and shares one row).
  void setControlsVisible(bool visible);

  /// Fits both axes to all data and follows new points until the user pans or zooms.
  void resetView();
  /// True while the axes follow the data (no manual pan/zoom since the last reset).
  bool isFollowing() const { return m_following; }

  /// The underlying chart, for tests and embedding.
  QCustomPlot* customPlot() const { return m_plot; }
  /// Redraws now (normally redraws are queued and coalesced).
  void replotNow();
  /// Number of points currently handed to QCustomPlot over all graphs (after decimation).
  std::size_t drawnPointCount() const;

  /// The point nearest to a pixel position of customPlot(), if the position is inside the axis rect.
  std::optional<PlotReadout> readoutAt(const QPointF& pixel) const;
  /// Moves the tracer and the read-out label to the point nearest `pixel` (what hovering does).
  void showReadoutAt(const QPointF& pixel);
  /// Hides the tracer and the read-out label.
  void hideReadout();
  /// The text of the read-out label, empty when hidden.
  QString readoutText() const;

  /// True when the legend is drawn: with two or more visible runs, as a row above the axis rect.
  bool isLegendShown() const;
  /// The names the legend lists: the display names of the visible runs, in model order (also
  /// when one run hides the legend).
  QStringList legendNames() const;
  /// The number of x ticks asked of the ticker, fitted to the axis width at the last replot.
  int xTickCount() const;

  /// Number of event marker lines currently drawn.
  int markerCount() const;
  /// Tooltip of the event markers within a few pixels of `pixel`; empty when none.
  QString markerTooltipAt(const QPointF& pixel) const;

  /// Writes the plot as an image of width × height pixels.
  bool saveImage(const QString& path, ImageFormat format, int width, int height, QString* error = nullptr);
  /// Writes the plot's data as CSV (see writePlotCsv for the columns).
  bool saveCsv(const QString& path, QString* error = nullptr) const;

 signals:
  /// The user changed a setting in this plot's own controls row.
  void settingsEdited(const dojo::widgets::PlotSettings& settings);
  /// The user clicked into the plot (panels use it to track the current plot).
  void activated(const QString& key);

 protected:
  /// Hides the read-out when the cursor leaves the chart.
  bool eventFilter(QObject* watched, QEvent* event) override;
  /// Draws a plot whose data changed while it was hidden.
  void showEvent(QShowEvent* event) override;

 private:
  struct Trace;

  void syncRuns();
  void onPointsAppended(const QString& runId, const QString& key);
  void onEventsChanged(const QString& runId);
  Trace* findTrace(const QString& runId) const;
  void styleTrace(Trace& trace);
  void rebuildMarkers(Trace& trace);
  void placeLegend();
  void fitLegendColumns();
  bool fitTicksToWidth();
  void positionMarkers(Trace& trace);
  void fitRanges();
  void applyLogScale();
  void updateDrawData(int columns, bool force);
  void scheduleReplot();
  void onMouseMove(QMouseEvent* event);
  void showContextMenu(const QPoint& pos);
  void exportInteractively(ImageFormat format);
  void exportCsvInteractively();

  QPointer<MetricSeriesModel> m_model;
  QString m_key;
  PlotSettings m_settings;
  QCustomPlot* m_plot = nullptr;
  PlotControlsWidget* m_controls = nullptr;
  QCPItemTracer* m_tracer = nullptr;
  QCPItemText* m_readoutLabel = nullptr;
  QSharedPointer<PlotAxisTicker> m_ticker;
  std::vector<std::unique_ptr<Trace>> m_traces;
  bool m_following = true;
  bool m_settingRange = false;
  bool m_dirty = false;
  bool m_forceRedecimate = false;
};

}  // namespace dojo::widgets
