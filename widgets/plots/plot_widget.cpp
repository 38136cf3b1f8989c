#include "widgets/plots/plot_widget.h"

#include <qcustomplot.h>
#include <QEvent>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

#include "widgets/plots/envelope_decimation.h"
#include "widgets/plots/metric_key.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_axis_ticker.h"
#include "widgets/plots/plot_controls_widget.h"
#include "widgets/plots/smoothed_trace.h"

namespace dojo::widgets {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kNeverDrawn = std::numeric_limits<std::size_t>::max();
// How close (pixels) the cursor must be to an event line to show its tooltip.
constexpr double kMarkerHitPixels = 4.0;
// Layer names: event lines below the raw traces, raw traces below the smoothed ones (on "main").
const QString kMarkerLayer = QStringLiteral("markers");
const QString kRawLayer = QStringLiteral("raw");
const QString kOverlayLayer = QStringLiteral("overlay");
// Plot layout rows: the title, then (with two or more runs) the legend, then the axis rect.
constexpr int kLegendRow = 1;
// Widest usual x tick label ("-88.8k", "8888.8"), measured to thin the ticks to the axis width.
const QString kWidestTickLabel = QStringLiteral("-88.8k");
// Width one legend entry takes at most (icon, run name, spacing), to choose the legend's columns.
constexpr int kLegendEntryPixels = 170;

// A series with no points, for runs that never logged this key.
const MetricSeries& emptySeries() {
  static const MetricSeries kEmpty;
  return kEmpty;
}

// Hands a decimated polyline to a graph; on a log axis non-positive values become gaps.
void setGraphPolyline(QCPGraph* graph, const Polyline& line, bool logY) {
  QVector<QCPGraphData> data(static_cast<qsizetype>(line.x.size()));
  for (std::size_t i = 0; i < line.x.size(); ++i) {
    const double y = (logY && !(line.y[i] > 0.0)) ? kNaN : line.y[i];
    data[static_cast<qsizetype>(i)] = QCPGraphData(line.x[i], y);
  }
  graph->data()->set(data, true);
}

// Integers print without decimals (steps, episodes); everything else with 6 significant digits.
QString formatNumber(double v) {
  if (std::isfinite(v) && std::abs(v) < 1e15 && v == std::floor(v)) return QString::number(static_cast<qint64>(v));
  return QString::number(v, 'g', 6);
}

// The position of a point on the current x axis.
double xOf(const PlotReadout& r, XAxisMode mode) {
  switch (mode) {
    case XAxisMode::Episodes:
      return r.episode;
    case XAxisMode::WallTime:
      return r.wallTime;
    case XAxisMode::Steps:
      break;
  }
  return r.step;
}

}  // namespace

/// One run's graphs, drawing cache and event items in this plot.
struct PlotWidget::Trace {
  QString runId;
  RunInfo info;
  QCPGraph* raw = nullptr;
  QCPGraph* smooth = nullptr;
  SmoothedTrace cache;
  std::vector<EventMarker> events;
  std::vector<QCPItemStraightLine*> lines;
  std::vector<QCPItemText*> labels;
  // What the graphs were last filled with, to skip decimation when nothing changed.
  std::size_t drawnVersion = kNeverDrawn;
  QCPRange drawnRange;
  int drawnColumns = -1;
  PlotSettings drawnSettings;
};

PlotWidget::PlotWidget(MetricSeriesModel* model, const QString& key, QWidget* parent)
    : QWidget(parent), m_model(model), m_key(key) {
  m_plot = new QCustomPlot(this);
  m_plot->setMinimumSize(240, 180);
  m_controls = new PlotControlsWidget(this);
  m_controls->setSettings(m_settings);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(m_controls);
  layout->addWidget(m_plot, 1);

  // Chart furniture: title row, axis labels; the legend waits (hidden) until a second run appears.
  m_plot->plotLayout()->insertRow(0);
  QFont titleFont = font();
  titleFont.setBold(true);
  m_plot->plotLayout()->addElement(0, 0, new QCPTextElement(m_plot, m_key, titleFont));
  m_plot->xAxis->setLabel(xAxisModeTitle(m_settings.xMode));
  m_plot->yAxis->setLabel(metricLeaf(m_key));
  QFont legendFont = font();
  legendFont.setPointSizeF(std::max(6.0, legendFont.pointSizeF() * 0.85));
  m_plot->legend->setFont(legendFont);
  m_plot->legend->setVisible(false);

  // The legend, when shown, is a row of entries between the title and the data, never over a curve.
  m_plot->legend->setBrush(Qt::NoBrush);
  m_plot->legend->setBorderPen(Qt::NoPen);
  m_plot->legend->setIconSize(18, 8);
  m_plot->legend->setMargins(QMargins(4, 0, 4, 0));
  m_plot->legend->setRowSpacing(0);
  m_plot->legend->setColumnSpacing(10);
  m_plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);

  // Steps and episodes read 20k, 1.5M; the tick count follows the axis width (set before each replot).
  m_ticker = QSharedPointer<PlotAxisTicker>(new PlotAxisTicker);
  m_ticker->setSiLabels(m_settings.xMode != XAxisMode::WallTime);
  m_plot->xAxis->setTicker(m_ticker);

  // Layers, bottom to top: grid, event lines, raw traces, smoothed traces (main), ..., read-out.
  m_plot->addLayer(kMarkerLayer, m_plot->layer(QStringLiteral("main")), QCustomPlot::limBelow);
  m_plot->addLayer(kRawLayer, m_plot->layer(QStringLiteral("main")), QCustomPlot::limBelow);

  // Pan with the mouse, zoom with the wheel, keep dragging light.
  m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  m_plot->setNoAntialiasingOnDrag(true);
  m_plot->setPlottingHint(QCP::phFastPolylines, true);
  m_plot->setMouseTracking(true);
  m_plot->installEventFilter(this);
  m_plot->setContextMenuPolicy(Qt::CustomContextMenu);

  // Hover read-out: a tracer on the nearest point and a label next to the cursor.
  m_tracer = new QCPItemTracer(m_plot);
  m_tracer->setLayer(kOverlayLayer);
  m_tracer->setStyle(QCPItemTracer::tsCircle);
  m_tracer->setSize(9);
  m_tracer->setBrush(Qt::white);
  m_tracer->setSelectable(false);
  m_tracer->setVisible(false);
  m_readoutLabel = new QCPItemText(m_plot);
  m_readoutLabel->setLayer(kOverlayLayer);
  m_readoutLabel->setClipToAxisRect(false);
  m_readoutLabel->position->setType(QCPItemPosition::ptAbsolute);
  m_readoutLabel->setTextAlignment(Qt::AlignLeft);
  m_readoutLabel->setPadding(QMargins(6, 4, 6, 4));
  m_readoutLabel->setBrush(QColor(255, 255, 255, 235));
  m_readoutLabel->setPen(QPen(QColor(140, 140, 140)));
  m_readoutLabel->setFont(legendFont);
  m_readoutLabel->setSelectable(false);
  m_readoutLabel->setVisible(false);

  // A pan or zoom by the user stops following; programmatic range changes are guarded.
  const auto stopFollowing = [this](const QCPRange&) {
    if (!m_settingRange) m_following = false;
  };
  connect(m_plot->xAxis, QOverload<const QCPRange&>::of(&QCPAxis::rangeChanged), this, stopFollowing);
  connect(m_plot->yAxis, QOverload<const QCPRange&>::of(&QCPAxis::rangeChanged), this, stopFollowing);
  // Decimate for the current view right before every replot.
  connect(m_plot, &QCustomPlot::beforeReplot, this, [this] {
    // Lay out first so the axis rect width (= pixel columns) matches the tick labels of the new ranges.
    const auto layOut = [this] {
      for (auto phase : {QCPLayoutElement::upPreparation, QCPLayoutElement::upMargins, QCPLayoutElement::upLayout})
        m_plot->plotLayout()->update(phase);
    };
    layOut();
    // As many x ticks as labels fit side by side; a changed count changes the margins, so lay out again.
    if (fitTicksToWidth()) layOut();
    int columns = m_plot->axisRect()->width();
    if (columns < 16) columns = std::max(m_plot->width(), 16);
    updateDrawData(columns, m_forceRedecimate);
    m_forceRedecimate = false;
  });
  connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { resetView(); });
  connect(m_plot, &QCustomPlot::mouseMove, this, &PlotWidget::onMouseMove);
  connect(m_plot, &QCustomPlot::mousePress, this, [this](QMouseEvent*) { emit activated(m_key); });
  connect(m_plot, &QWidget::customContextMenuRequested, this, &PlotWidget::showContextMenu);
  connect(m_controls, &PlotControlsWidget::settingsEdited, this, [this](const PlotSettings& s) {
    setSettings(s);
    emit settingsEdited(s);
  });

  // Follow the model.
  if (m_model) {
    connect(m_model, &MetricSeriesModel::runsChanged, this, &PlotWidget::syncRuns);
    connect(m_model, &MetricSeriesModel::modelReset, this, &PlotWidget::syncRuns);
    connect(m_model, &MetricSeriesModel::pointsAppended, this, &PlotWidget::onPointsAppended);
    connect(m_model, &MetricSeriesModel::eventsChanged, this, &PlotWidget::onEventsChanged);
  }
  syncRuns();
  fitRanges();
}

PlotWidget::~PlotWidget() = default;

PlotWidget::Trace* PlotWidget::findTrace(const QString& runId) const {
  for (const auto& trace : m_traces)
    if (trace->runId == runId) return trace.get();
  return nullptr;
}

void PlotWidget::syncRuns() {
  const QStringList ids = m_model ? m_model->runIds() : QStringList();

  // Traces of removed runs take their graphs and event items with them.
  std::vector<std::unique_ptr<Trace>> ordered;
  for (auto& trace : m_traces) {
    if (ids.contains(trace->runId)) continue;
    for (auto* line : trace->lines) m_plot->removeItem(line);
    for (auto* label : trace->labels) m_plot->removeItem(label);
    m_plot->removeGraph(trace->raw);
    m_plot->removeGraph(trace->smooth);
    trace.reset();
  }

  // Existing runs keep their caches; new runs get graphs and a cache at the current smoothing.
  for (const QString& id : ids) {
    auto it = std::find_if(m_traces.begin(), m_traces.end(), [&](const auto& t) { return t && t->runId == id; });
    std::unique_ptr<Trace> trace;
    if (it != m_traces.end()) {
      trace = std::move(*it);
    } else {
      trace = std::make_unique<Trace>();
      trace->runId = id;
      trace->raw = m_plot->addGraph();
      trace->raw->setLayer(kRawLayer);
      trace->raw->removeFromLegend();
      trace->smooth = m_plot->addGraph();
      for (QCPGraph* g : {trace->raw, trace->smooth}) {
        g->setSelectable(QCP::stNone);
        g->setAdaptiveSampling(true);
      }
      const MetricSeries* series = m_model->series(id, m_key);
      trace->cache.setSmoothing(m_settings.smoothing, series ? *series : emptySeries());
    }
    trace->info = m_model->runInfo(id);
    if (const MetricSeries* series = m_model->series(id, m_key)) trace->cache.sync(*series);
    styleTrace(*trace);
    rebuildMarkers(*trace);  // colours and visibility may have changed
    ordered.push_back(std::move(trace));
  }
  m_traces = std::move(ordered);
  placeLegend();

  if (m_following) fitRanges();
  scheduleReplot();
}

void PlotWidget::styleTrace(Trace& trace) {
  // Smoothed trace in the run colour; the raw one faded behind it (hidden without smoothing).
  const QColor colour = trace.info.colour;
  QColor faded = colour;
  faded.setAlpha(60);
  trace.smooth->setPen(QPen(colour, 1.8));
  trace.smooth->setName(trace.info.displayName);
  trace.raw->setPen(QPen(faded, 1.0));
  trace.smooth->setVisible(trace.info.visible);
  trace.raw->setVisible(trace.info.visible && m_settings.smoothing > 0.0);
  if (trace.info.visible)
    trace.smooth->addToLegend();
  else
    trace.smooth->removeFromLegend();
  for (auto* line : trace.lines) line->setVisible(trace.info.visible);
  for (auto* label : trace.labels) label->setVisible(trace.info.visible);
  trace.drawnVersion = kNeverDrawn;
}

void PlotWidget::rebuildMarkers(Trace& trace) {
  for (auto* line : trace.lines) m_plot->removeItem(line);
  for (auto* label : trace.labels) m_plot->removeItem(label);
  trace.lines.clear();
  trace.labels.clear();
  trace.events = m_model ? m_model->events(trace.runId) : std::vector<EventMarker>{};

  // One dashed vertical line per event plus its short label at the top of the axis rect.
  QColor colour = trace.info.colour;
  colour.setAlpha(170);
  QFont labelFont = font();
  labelFont.setPointSizeF(std::max(6.0, labelFont.pointSizeF() * 0.75));
  for (const EventMarker& event : trace.events) {
    auto* line = new QCPItemStraightLine(m_plot);
    line->setLayer(kMarkerLayer);
    line->setPen(QPen(colour, 1.0, Qt::DashLine));
    line->setSelectable(false);
    auto* label = new QCPItemText(m_plot);
    label->setLayer(kMarkerLayer);
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    label->setPadding(QMargins(2, 1, 2, 1));
    label->setFont(labelFont);
    label->setColor(colour);
    label->setText(event.label);
    label->setSelectable(false);
    trace.lines.push_back(line);
    trace.labels.push_back(label);
  }
  positionMarkers(trace);
}

void PlotWidget::positionMarkers(Trace& trace) {
  const MetricSeries* series = m_model ? m_model->series(trace.runId, m_key) : nullptr;
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    const EventMarker& event = trace.events[i];
    // Steps and wall time are stored with the event; episodes come from this run's series.
    double x = event.step;
    if (m_settings.xMode == XAxisMode::WallTime) x = event.wallTime;
    if (m_settings.xMode == XAxisMode::Episodes) {
      x = kNaN;
      if (series && !series->empty()) {
        const std::size_t at = std::min(lowerBoundIndex(series->x(XAxisMode::Steps), event.step), series->size() - 1);
        x = series->x(XAxisMode::Episodes)[at];
      }
    }
    const bool shown = std::isfinite(x) && trace.info.visible;
    // Two points on the same x at y = 1 and 2 are valid on both linear and log axes.
    trace.lines[i]->point1->setCoords(x, 1.0);
    trace.lines[i]->point2->setCoords(x, 2.0);
    trace.labels[i]->position->setCoords(x, 0.0);
    trace.lines[i]->setVisible(shown);
    trace.labels[i]->setVisible(shown);
  }
}

void PlotWidget::onPointsAppended(const QString& runId, const QString& key) {
  if (key != m_key || !m_model) return;
  Trace* trace = findTrace(runId);
  const MetricSeries* series = m_model->series(runId, key);
  if (!trace || !series) return;
  // Only the new tail is smoothed and summarized.
  trace->cache.sync(*series);
  if (m_settings.xMode == XAxisMode::Episodes) positionMarkers(*trace);
  if (m_following) fitRanges();
  scheduleReplot();
}

void PlotWidget::onEventsChanged(const QString& runId) {
  if (Trace* trace = findTrace(runId)) {
    rebuildMarkers(*trace);
    scheduleReplot();
  }
}

void PlotWidget::setSettings(const PlotSettings& requested) {
  PlotSettings settings = requested;
  settings.smoothing = std::isfinite(settings.smoothing) ? std::clamp(settings.smoothing, 0.0, kMaxSmoothing) : 0.0;
  if (settings == m_settings) return;
  const PlotSettings old = m_settings;
  m_settings = settings;
  m_controls->setSettings(settings);

  // A new weight recomputes every smoothed value (the only full pass over the data).
  if (settings.smoothing != old.smoothing) {
    for (auto& trace : m_traces) {
      const MetricSeries* series = m_model ? m_model->series(trace->runId, m_key) : nullptr;
      trace->cache.setSmoothing(settings.smoothing, series ? *series : emptySeries());
      styleTrace(*trace);
    }
  }
  // A new x unit moves the markers and needs fresh ranges; so does a new y scale.
  if (settings.xMode != old.xMode) {
    m_plot->xAxis->setLabel(xAxisModeTitle(settings.xMode));
    m_ticker->setSiLabels(settings.xMode != XAxisMode::WallTime);
    for (auto& trace : m_traces) positionMarkers(*trace);
  }
  if (settings.logY != old.logY) applyLogScale();
  if (m_following || settings.xMode != old.xMode || settings.logY != old.logY) {
    const bool following = m_following;
    fitRanges();
    m_following = following || settings.xMode != old.xMode;
  }
  hideReadout();
  scheduleReplot();
}

void PlotWidget::setSmoothing(double weight) {
  PlotSettings s = m_settings;
  s.smoothing = weight;
  setSettings(s);
}

void PlotWidget::setXAxisMode(XAxisMode mode) {
  PlotSettings s = m_settings;
  s.xMode = mode;
  setSettings(s);
}

void PlotWidget::setLogScale(bool on) {
  PlotSettings s = m_settings;
  s.logY = on;
  setSettings(s);
}

void PlotWidget::setControlsVisible(bool visible) { m_controls->setVisible(visible); }

void PlotWidget::placeLegend() {
  // One run needs no legend (the title names the key, the colour is the run's); two or more get a
  // row of entries above the axis rect, so the legend never covers the data.
  int visibleRuns = 0;
  for (const auto& trace : m_traces) visibleRuns += trace->info.visible ? 1 : 0;
  const bool shown = visibleRuns >= 2;
  QCPLegend* legend = m_plot->legend;
  QCPLayoutGrid* layout = m_plot->plotLayout();
  if (shown && legend->layout() != layout) {
    m_plot->axisRect()->insetLayout()->take(legend);
    layout->insertRow(kLegendRow);
    layout->addElement(kLegendRow, 0, legend);
    layout->setRowStretchFactor(kLegendRow, 0.001);
  } else if (!shown && legend->layout() == layout) {
    // Out of the grid (the empty row collapses), parked hidden in the axis rect's inset layout.
    layout->take(legend);
    layout->simplify();
    m_plot->axisRect()->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  }
  legend->setVisible(shown);
  fitLegendColumns();
}

void PlotWidget::fitLegendColumns() {
  // Entries fill a row, wrapping when the plot is too narrow for all of them.
  QCPLegend* legend = m_plot->legend;
  const int wrap = std::clamp(m_plot->width() / kLegendEntryPixels, 1, std::max(legend->itemCount(), 1));
  if (legend->wrap() == wrap) return;
  legend->setWrap(wrap);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
}

bool PlotWidget::fitTicksToWidth() {
  fitLegendColumns();
  const QFontMetrics metrics(m_plot->xAxis->tickLabelFont());
  const int count = tickCountForWidth(m_plot->axisRect()->width(), metrics.horizontalAdvance(kWidestTickLabel));
  if (count == m_ticker->tickCount()) return false;
  m_ticker->setTickCount(count);
  return true;
}

bool PlotWidget::isLegendShown() const { return m_plot->legend->visible(); }

QStringList PlotWidget::legendNames() const {
  QStringList names;
  for (const auto& trace : m_traces)
    if (trace->info.visible) names << trace->info.displayName;
  return names;
}

int PlotWidget::xTickCount() const { return m_ticker->tickCount(); }

void PlotWidget::applyLogScale() {
  m_settingRange = true;
  if (m_settings.logY) {
    m_plot->yAxis->setScaleType(QCPAxis::stLogarithmic);
    m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    m_plot->yAxis->setNumberFormat(QStringLiteral("eb"));
    m_plot->yAxis->setNumberPrecision(0);
  } else {
    m_plot->yAxis->setScaleType(QCPAxis::stLinear);
    m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
    m_plot->yAxis->setNumberFormat(QStringLiteral("gb"));
    m_plot->yAxis->setNumberPrecision(6);
  }
  m_settingRange = false;
}

void PlotWidget::resetView() {
  fitRanges();
  m_following = true;
  scheduleReplot();
}

void PlotWidget::fitRanges() {
  // Data bounds from the min/max trees: O(log n) per run, however long the series.
  double xLo = kInf, xHi = -kInf, yLo = kInf, yHi = -kInf, positiveLo = kInf;
  const bool rawShown = m_settings.smoothing > 0.0;
  for (const auto& trace : m_traces) {
    const std::size_t n = trace->cache.size();
    const MetricSeries* series = m_model ? m_model->series(trace->runId, m_key) : nullptr;
    if (!trace->info.visible || n == 0 || !series) continue;
    const std::vector<double>& xs = series->x(m_settings.xMode);
    xLo = std::min(xLo, xs.front());
    xHi = std::max(xHi, xs[n - 1]);
    const auto include = [&](const MinMaxPyramid& pyramid, const std::vector<double>& values) {
      const RangeExtremes ext = pyramid.query(values, 0, n);
      if (ext.minIndex == RangeExtremes::kNone) return;
      yLo = std::min(yLo, values[ext.minIndex]);
      yHi = std::max(yHi, values[ext.maxIndex]);
    };
    if (rawShown) include(trace->cache.rawPyramid(), series->values());
    include(trace->cache.smoothedPyramid(), trace->cache.smoothed());
    positiveLo = std::min(positiveLo, trace->cache.minPositive());
  }

  // x: the data span, or a unit window around a single point / an empty plot.
  if (!(xLo <= xHi)) xLo = 0.0, xHi = 1.0;
  if (xHi - xLo <= 0.0) xLo -= 0.5, xHi += 0.5;

  // y: 5 % padding; on a log axis the padding is a factor and only positive values count.
  double lo = 0.0, hi = 1.0;
  if (m_settings.logY) {
    lo = 0.1, hi = 10.0;
    if (std::isfinite(positiveLo)) {
      lo = positiveLo;
      hi = std::max(yHi, positiveLo);
      const double factor = hi > lo ? std::pow(hi / lo, 0.05) : 2.0;
      lo /= factor;
      hi *= factor;
    }
  } else if (yLo <= yHi) {
    const double span = yHi - yLo;
    const double pad = span > 0.0 ? 0.05 * span : (yHi != 0.0 ? 0.1 * std::abs(yHi) : 0.5);
    lo = yLo - pad;
    hi = yHi + pad;
  }

  m_settingRange = true;
  m_plot->xAxis->setRange(xLo, xHi);
  m_plot->yAxis->setRange(lo, hi);
  m_settingRange = false;
}

void PlotWidget::updateDrawData(int columns, bool force) {
  const QCPRange range = m_plot->xAxis->range();
  const bool rawShown = m_settings.smoothing > 0.0;
  Polyline line;
  for (auto& trace : m_traces) {
    const MetricSeries* series = m_model ? m_model->series(trace->runId, m_key) : nullptr;
    const std::size_t n = series ? std::min(trace->cache.size(), series->size()) : 0;
    if (!trace->info.visible || n == 0) {
      trace->raw->data()->clear();
      trace->smooth->data()->clear();
      trace->drawnVersion = kNeverDrawn;
      continue;
    }
    // Nothing changed since the last fill: keep the graphs as they are.
    if (!force && trace->drawnVersion == trace->cache.version() && trace->drawnRange == range &&
        trace->drawnColumns == columns && trace->drawnSettings == m_settings)
      continue;

    // Envelope of the visible range for the raw and the smoothed values.
    const std::span<const double> xs(series->x(m_settings.xMode).data(), n);
    if (rawShown) {
      decimateEnvelope(xs, std::span<const double>(series->values().data(), n), trace->cache.rawPyramid(), range.lower,
                       range.upper, columns, line);
      setGraphPolyline(trace->raw, line, m_settings.logY);
    } else {
      trace->raw->data()->clear();
    }
    decimateEnvelope(xs, std::span<const double>(trace->cache.smoothed().data(), n), trace->cache.smoothedPyramid(),
                     range.lower, range.upper, columns, line);
    setGraphPolyline(trace->smooth, line, m_settings.logY);

    trace->drawnVersion = trace->cache.version();
    trace->drawnRange = range;
    trace->drawnColumns = columns;
    trace->drawnSettings = m_settings;
  }
}

void PlotWidget::scheduleReplot() {
  // Hidden plots only remember that they are stale; showEvent draws them.
  if (!isVisible()) {
    m_dirty = true;
    return;
  }
  m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::replotNow() {
  m_dirty = false;
  m_plot->replot(QCustomPlot::rpImmediateRefresh);
}

void PlotWidget::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (m_dirty) {
    m_dirty = false;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
  }
}

std::size_t PlotWidget::drawnPointCount() const {
  std::size_t count = 0;
  for (const auto& trace : m_traces)
    count += static_cast<std::size_t>(trace->raw->dataCount() + trace->smooth->dataCount());
  return count;
}

std::optional<PlotReadout> PlotWidget::readoutAt(const QPointF& pixel) const {
  if (!m_model || !m_plot->axisRect()->rect().contains(pixel.toPoint())) return std::nullopt;
  const double xCoord = m_plot->xAxis->pixelToCoord(pixel.x());

  // Per run, the point nearest in x; among runs, the one nearest in pixels to the cursor.
  std::optional<PlotReadout> best;
  double bestDistance = kInf;
  for (const auto& trace : m_traces) {
    const MetricSeries* series = m_model->series(trace->runId, m_key);
    const std::size_t n = series ? std::min(trace->cache.size(), series->size()) : 0;
    if (!trace->info.visible || n == 0) continue;
    const std::vector<double>& xs = series->x(m_settings.xMode);
    const std::size_t i = std::min(nearestIndex(xs, xCoord), n - 1);
    const double raw = series->values()[i];
    const double smoothed = trace->cache.smoothed()[i];
    const double dx = m_plot->xAxis->coordToPixel(xs[i]) - pixel.x();
    double dy = std::abs(m_plot->yAxis->coordToPixel(smoothed) - pixel.y());
    if (m_settings.smoothing > 0.0) dy = std::min(dy, std::abs(m_plot->yAxis->coordToPixel(raw) - pixel.y()));
    const double distance = std::hypot(dx, std::isfinite(dy) ? dy : 1e9);
    if (distance < bestDistance) {
      bestDistance = distance;
      const MetricPoint p = series->point(i);
      best = PlotReadout{trace->runId, trace->info.displayName, p.step, p.episode, p.wallTime, raw, smoothed};
    }
  }
  return best;
}

void PlotWidget::showReadoutAt(const QPointF& pixel) {
  const std::optional<PlotReadout> r = readoutAt(pixel);
  if (!r) {
    hideReadout();
    return;
  }
  // Tracer on the smoothed point in the run's colour.
  const RunInfo info = m_model->runInfo(r->runId);
  m_tracer->position->setCoords(xOf(*r, m_settings.xMode), r->smoothed);
  m_tracer->setPen(QPen(info.colour, 2.0));
  m_tracer->setVisible(true);

  // Label text: run, all three x units, raw and smoothed value.
  m_readoutLabel->setText(tr("%1\nstep %2 · episode %3 · %4 s\nraw %5 · smoothed %6")
                              .arg(r->runName, formatNumber(r->step), formatNumber(r->episode),
                                   formatNumber(r->wallTime), formatNumber(r->raw), formatNumber(r->smoothed)));
  // The label sits beside the cursor, flipped toward the centre so it stays inside the plot.
  const QRect rect = m_plot->axisRect()->rect();
  const bool right = pixel.x() > rect.center().x();
  const bool below = pixel.y() > rect.center().y();
  Qt::Alignment align = (right ? Qt::AlignRight : Qt::AlignLeft) | (below ? Qt::AlignBottom : Qt::AlignTop);
  m_readoutLabel->setPositionAlignment(align);
  m_readoutLabel->position->setCoords(pixel.x() + (right ? -14 : 14), pixel.y() + (below ? -14 : 14));
  m_readoutLabel->setVisible(true);
  m_plot->layer(kOverlayLayer)->replot();
}

void PlotWidget::hideReadout() {
  if (!m_tracer->visible() && !m_readoutLabel->visible()) return;
  m_tracer->setVisible(false);
  m_readoutLabel->setVisible(false);
  m_plot->layer(kOverlayLayer)->replot();
}

QString PlotWidget::readoutText() const { return m_readoutLabel->visible() ? m_readoutLabel->text() : QString(); }

int PlotWidget::markerCount() const {
  int count = 0;
  for (const auto& trace : m_traces)
    for (const auto* line : trace->lines) count += line->visible() ? 1 : 0;
  return count;
}

QString PlotWidget::markerTooltipAt(const QPointF& pixel) const {
  if (!m_plot->axisRect()->rect().contains(pixel.toPoint())) return {};
  QStringList parts;
  for (const auto& trace : m_traces) {
    for (std::size_t i = 0; i < trace->lines.size(); ++i) {
      if (!trace->lines[i]->visible()) continue;
      const double px = m_plot->xAxis->coordToPixel(trace->lines[i]->point1->coords().x());
      if (std::abs(px - pixel.x()) > kMarkerHitPixels) continue;
      const EventMarker& e = trace->events[i];
      parts << tr("%1 @ step %2: %3")
                   .arg(trace->info.displayName, formatNumber(e.step), e.tooltip.isEmpty() ? e.label : e.tooltip);
    }
  }
  return parts.join(QLatin1Char('\n'));
}

void PlotWidget::onMouseMove(QMouseEvent* event) {
  // While dragging the view the read-out would only flicker.
  if (event->buttons() != Qt::NoButton) {
    hideReadout();
    return;
  }
  const QPointF pos = event->position();
  showReadoutAt(pos);
  const QString tip = markerTooltipAt(pos);
  if (tip.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(m_plot->mapToGlobal(pos.toPoint()), tip, m_plot);
}

bool PlotWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_plot && event->type() == QEvent::Leave) hideReadout();
  return QWidget::eventFilter(watched, event);
}

bool PlotWidget::saveImage(const QString& path, ImageFormat format, int width, int height, QString* error) {
  // Decimate for the output width (not the screen's), without the hover read-out.
  hideReadout();
  updateDrawData(std::max(width, 16), true);
  const bool ok = saveCustomPlotImage(m_plot, path, format, width, height, error);
  m_forceRedecimate = true;
  scheduleReplot();
  return ok;
}

bool PlotWidget::saveCsv(const QString& path, QString* error) const {
  if (!m_model) {
    if (error) *error = tr("no data model");
    return false;
  }
  return writePlotCsv(*m_model, m_key, m_settings.smoothing, path, error);
}

void PlotWidget::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, &PlotWidget::resetView);
  menu.addSeparator();
  menu.addAction(tr("Export PNG…"), this, [this] { exportInteractively(ImageFormat::Png); });
  menu.addAction(tr("Export PDF…"), this, [this] { exportInteractively(ImageFormat::Pdf); });
  menu.addAction(tr("Export SVG…"), this, [this] { exportInteractively(ImageFormat::Svg); });
  menu.addAction(tr("Export CSV…"), this, &PlotWidget::exportCsvInteractively);
  menu.exec(m_plot->mapToGlobal(pos));
}

void PlotWidget::exportInteractively(ImageFormat format) {
  const QString suffix = imageFormatSuffix(format);
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export plot"), metricFileStem(m_key) + QLatin1Char('.') + suffix,
                                   tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix));
  if (path.isEmpty()) return;
  QString error;
  if (!saveImage(path, format, std::max(m_plot->width(), 800), std::max(m_plot->height(), 500), &error))
    QMessageBox::warning(this, tr("Export failed"), error);
}

void PlotWidget::exportCsvInteractively() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export data"), metricFileStem(m_key) + QStringLiteral(".csv"), tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveCsv(path, &error)) QMessageBox::warning(this, tr("Export failed"), error);
}

}  // namespace dojo::widgets
