// PlotWidget: event markers, hover read-out, x-mode and log switching, follow/reset, millions of points.
#include <qcustomplot.h>
#include <QtTest>

#include <cmath>

#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_axis_ticker.h"
#include "widgets/plots/plot_widget.h"

using namespace dojo::widgets;

namespace {
const QString kKey = QStringLiteral("rollout/ep_return");

// n points: one episode per 200 steps, 50 steps per second, value f(step).
std::vector<MetricPoint> curve(int from, int to, double (*f)(double)) {
  std::vector<MetricPoint> points;
  for (int i = from; i < to; ++i) {
    const double step = 200.0 * i;
    points.push_back({step, double(i), step / 50.0, f(step)});
  }
  return points;
}
double rising(double step) { return 100.0 * (1.0 - std::exp(-step / 20000.0)) + 5.0 * std::sin(step / 900.0); }
double falling(double step) { return 80.0 * std::exp(-step / 30000.0) + 1.0; }

// A model with two runs over 100 points each and one event in the first run.
void fill(MetricSeriesModel& model) {
  model.addRun({QStringLiteral("a"), QStringLiteral("PPO seed 1"), QColor(31, 119, 180)});
  model.addRun({QStringLiteral("b"), QStringLiteral("PPO seed 2"), QColor(255, 127, 14)});
  model.appendBatch(QStringLiteral("a"), kKey, curve(0, 100, rising));
  model.appendBatch(QStringLiteral("b"), kKey, curve(0, 100, falling));
  model.addEvent(QStringLiteral("a"),
                 {10000.0, 200.0, QStringLiteral("lr"), QStringLiteral("learning_rate 3e-4 → 1e-3")});
}

// Shows a plot at a fixed size and draws it once so the axis rect has its real geometry.
void showAndDraw(PlotWidget& plot) {
  plot.resize(800, 500);
  plot.show();
  QVERIFY(QTest::qWaitForWindowExposed(&plot));
  plot.replotNow();
}
}  // namespace

class PlotWidgetTest : public QObject {
  Q_OBJECT

 private slots:
  void drawsOneRawAndOneSmoothedGraphPerRun() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();
    QCOMPARE(qcp->graphCount(), 4);
    // The legend lists each run once (the faded raw traces stay out of it).
    QCOMPARE(qcp->legend->itemCount(), 2);
    QVERIFY(qcp->legend->hasItemWithPlottable(qcp->graph(1)));
    QCOMPARE(qcp->graph(1)->name(), QStringLiteral("PPO seed 1"));
    QVERIFY(plot.drawnPointCount() > 0);

    // Without smoothing only the smoothed (= raw) trace is drawn.
    plot.setSmoothing(0.0);
    plot.replotNow();
    QVERIFY(!qcp->graph(0)->visible());
    QCOMPARE(qcp->graph(0)->dataCount(), 0);

    // Hiding a run removes it from the legend and the drawing.
    model.setRunVisible(QStringLiteral("b"), false);
    plot.replotNow();
    QCOMPARE(qcp->legend->itemCount(), 1);
    QCOMPARE(qcp->graph(3)->dataCount(), 0);
  }

  void legendSitsOutsideTheDataAndOnlyForSeveralRuns() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();

    // Two runs: a legend row above the axis rect, not overlapping the data area.
    QVERIFY(plot.isLegendShown());
    QCOMPARE(plot.legendNames(), (QStringList{QStringLiteral("PPO seed 1"), QStringLiteral("PPO seed 2")}));
    QVERIFY(qcp->legend->layout() == qcp->plotLayout());
    const QRect legendRect = qcp->legend->outerRect();
    const QRect dataRect = qcp->axisRect()->rect();
    QVERIFY2(!legendRect.intersects(dataRect), qPrintable(QString("legend %1,%2 %3x%4 over data top %5")
                                                              .arg(legendRect.x())
                                                              .arg(legendRect.y())
                                                              .arg(legendRect.width())
                                                              .arg(legendRect.height())
                                                              .arg(dataRect.top())));
    QVERIFY(legendRect.bottom() <= dataRect.top());

    // One run: no legend at all, and the data area grows into its row.
    model.setRunVisible(QStringLiteral("b"), false);
    plot.replotNow();
    QVERIFY(!plot.isLegendShown());
    QCOMPARE(plot.legendNames(), QStringList{QStringLiteral("PPO seed 1")});
    QVERIFY(qcp->axisRect()->rect().top() < dataRect.top());
    model.setRunVisible(QStringLiteral("b"), true);
    plot.replotNow();
    QVERIFY(plot.isLegendShown());
  }

  void stepTicksAreThinnedToTheAxisWidthWithSiLabels() {
    QCOMPARE(dojo::widgets::formatSiNumber(0.0), QStringLiteral("0"));
    QCOMPARE(dojo::widgets::formatSiNumber(950.0), QStringLiteral("950"));
    QCOMPARE(dojo::widgets::formatSiNumber(20000.0), QStringLiteral("20k"));
    QCOMPARE(dojo::widgets::formatSiNumber(1500000.0), QStringLiteral("1.5M"));
    QCOMPARE(dojo::widgets::formatSiNumber(-2500.0), QStringLiteral("-2.5k"));
    QCOMPARE(dojo::widgets::formatSiNumber(2.5e9), QStringLiteral("2.5G"));
    QCOMPARE(dojo::widgets::formatSiNumber(999999.0), QStringLiteral("1M"));
    QCOMPARE(dojo::widgets::formatSiNumber(125000.0), QStringLiteral("125k"));
    QCOMPARE(dojo::widgets::tickCountForWidth(10, 40), 2);
    QCOMPARE(dojo::widgets::tickCountForWidth(400, 40), 5);

    // A plot as narrow as one of the studio's at 1280 × 800, over 1.2M steps.
    MetricSeriesModel model;
    model.addRun({QStringLiteral("a"), QStringLiteral("run"), QColor(31, 119, 180)});
    std::vector<MetricPoint> points;
    for (int i = 0; i <= 600; ++i) points.push_back({i * 2000.0, double(i), i * 0.5, std::sin(i * 0.05)});
    model.appendBatch(QStringLiteral("a"), kKey, points);
    for (const int width : {300, 420, 900}) {
      PlotWidget plot(&model, kKey);
      plot.resize(width, 260);
      plot.show();
      QVERIFY(QTest::qWaitForWindowExposed(&plot));
      plot.replotNow();
      QCPAxis* x = plot.customPlot()->xAxis;
      const QVector<double> ticks = x->tickVector();
      const QVector<QString> labels = x->tickVectorLabels();
      QVERIFY(ticks.size() >= 2);
      // SI labels (e.g. 400k, 1.2M) that never run into each other.
      const QFontMetrics metrics(x->tickLabelFont());
      QVERIFY2(labels.join(' ').contains('k') || labels.join(' ').contains('M'), qPrintable(labels.join(' ')));
      for (int i = 1; i < ticks.size(); ++i) {
        const double gap = x->coordToPixel(ticks[i]) - x->coordToPixel(ticks[i - 1]);
        const double needed = (metrics.horizontalAdvance(labels[i]) + metrics.horizontalAdvance(labels[i - 1])) / 2.0;
        QVERIFY2(
            gap > needed + 8,
            qPrintable(
                QString("width %1: %2 and %3 only %4 px apart").arg(width).arg(labels[i - 1], labels[i]).arg(gap)));
      }
    }
  }

  void eventMarkersAreDrawnWithTooltips() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCOMPARE(plot.markerCount(), 1);
    QCustomPlot* qcp = plot.customPlot();

    // The line sits at step 10000; hovering near it gives the event's tooltip.
    const double px = qcp->xAxis->coordToPixel(10000.0);
    const double py = qcp->axisRect()->center().y();
    const QString tip = plot.markerTooltipAt(QPointF(px + 2, py));
    QVERIFY2(tip.contains(QStringLiteral("learning_rate 3e-4 → 1e-3")), qPrintable(tip));
    QVERIFY(tip.contains(QStringLiteral("PPO seed 1")));
    QVERIFY(plot.markerTooltipAt(QPointF(px + 40, py)).isEmpty());

    // More events add lines; a hidden run hides its lines.
    model.addEvent(QStringLiteral("b"), {15000.0, 300.0, QStringLiteral("perturb"), QString()});
    QCOMPARE(plot.markerCount(), 2);
    model.setRunVisible(QStringLiteral("a"), false);
    QCOMPARE(plot.markerCount(), 1);
  }

  void markersFollowTheXAxisMode() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();
    const double py = qcp->axisRect()->center().y();

    // Wall time: the event's own time (200 s). Episodes: the episode logged at step 10000 (= 50).
    plot.setXAxisMode(XAxisMode::WallTime);
    plot.replotNow();
    QVERIFY(!plot.markerTooltipAt(QPointF(qcp->xAxis->coordToPixel(200.0), py)).isEmpty());
    plot.setXAxisMode(XAxisMode::Episodes);
    plot.replotNow();
    QVERIFY(!plot.markerTooltipAt(QPointF(qcp->xAxis->coordToPixel(50.0), py)).isEmpty());
  }

  void xModeSwitchingChangesAxisAndRange() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();
    // Steps: the data spans 0 .. 99·200.
    QCOMPARE(qcp->xAxis->range().lower, 0.0);
    QCOMPARE(qcp->xAxis->range().upper, 19800.0);
    QCOMPARE(qcp->xAxis->label(), QStringLiteral("Steps"));

    plot.setXAxisMode(XAxisMode::Episodes);
    plot.replotNow();
    QCOMPARE(qcp->xAxis->range().upper, 99.0);
    QCOMPARE(qcp->xAxis->label(), QStringLiteral("Episodes"));
    QCOMPARE(qcp->graph(1)->data()->at(qcp->graph(1)->dataCount() - 1)->key, 99.0);

    plot.setXAxisMode(XAxisMode::WallTime);
    plot.replotNow();
    QCOMPARE(qcp->xAxis->range().upper, 396.0);
    QCOMPARE(qcp->xAxis->label(), QStringLiteral("Wall time (s)"));
  }

  void hoverReadoutShowsNearestPoint() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    plot.setSmoothing(0.0);  // smoothed == raw, so the pixel of the raw value is exact
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();

    // Aim at run b's point 30 (step 6000).
    const double step = 6000.0;
    const QPointF pixel(qcp->xAxis->coordToPixel(step), qcp->yAxis->coordToPixel(falling(step)));
    const std::optional<PlotReadout> r = plot.readoutAt(pixel);
    QVERIFY(r.has_value());
    QCOMPARE(r->runId, QStringLiteral("b"));
    QCOMPARE(r->step, step);
    QCOMPARE(r->episode, 30.0);
    QCOMPARE(r->wallTime, 120.0);
    QCOMPARE(r->raw, falling(step));
    QCOMPARE(r->smoothed, falling(step));

    plot.showReadoutAt(pixel);
    QVERIFY(plot.readoutText().contains(QStringLiteral("PPO seed 2")));
    QVERIFY(plot.readoutText().contains(QStringLiteral("step 6000")));
    plot.hideReadout();
    QVERIFY(plot.readoutText().isEmpty());
    // Outside the axis rect there is nothing to read.
    QVERIFY(!plot.readoutAt(QPointF(1, 1)).has_value());

    // With smoothing the read-out reports both values.
    plot.setSmoothing(0.9);
    const std::optional<PlotReadout> s = plot.readoutAt(pixel);
    QVERIFY(s.has_value());
    QVERIFY(s->smoothed != s->raw);
  }

  void logScaleToggle() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();
    plot.setLogScale(true);
    plot.replotNow();
    QCOMPARE(qcp->yAxis->scaleType(), QCPAxis::stLogarithmic);
    QVERIFY(qcp->yAxis->range().lower > 0.0);
    // The rising curve starts at 0: that point becomes a gap instead of a line to -infinity.
    QVERIFY(std::isnan(qcp->graph(0)->data()->at(0)->value));
    plot.setLogScale(false);
    plot.replotNow();
    QCOMPARE(qcp->yAxis->scaleType(), QCPAxis::stLinear);
  }

  void followsNewDataUntilTheUserZoomsAndResetsOnDoubleClick() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    showAndDraw(plot);
    QCustomPlot* qcp = plot.customPlot();
    QVERIFY(plot.isFollowing());

    // New points extend the range while following.
    model.appendBatch(QStringLiteral("a"), kKey, curve(100, 150, rising));
    QCOMPARE(qcp->xAxis->range().upper, 149 * 200.0);

    // A manual range change (as a drag/zoom does) stops following.
    qcp->xAxis->setRange(1000, 5000);
    QVERIFY(!plot.isFollowing());
    model.appendBatch(QStringLiteral("a"), kKey, curve(150, 160, rising));
    QCOMPARE(qcp->xAxis->range().upper, 5000.0);

    // A double-click fits everything again.
    const QPoint centre = qcp->axisRect()->center();
    QTest::mouseDClick(qcp, Qt::LeftButton, Qt::NoModifier, centre);
    QVERIFY(plot.isFollowing());
    QCOMPARE(qcp->xAxis->range().upper, 159 * 200.0);

    // Wheel zoom also counts as manual.
    QWheelEvent wheel(QPointF(centre), qcp->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(qcp, &wheel);
    QVERIFY(!plot.isFollowing());
    QVERIFY(qcp->xAxis->range().size() < 159 * 200.0);
  }

  void ownControlsChangeTheSettings() {
    MetricSeriesModel model;
    fill(model);
    PlotWidget plot(&model, kKey);
    QSignalSpy edited(&plot, &PlotWidget::settingsEdited);
    // The standalone widget shows its own controls; find the slider among its children.
    auto* slider = plot.findChild<QSlider*>();
    QVERIFY(slider);
    slider->setValue(950);
    QCOMPARE(edited.count(), 1);
    QCOMPARE(plot.settings().smoothing, 0.95);
  }

  void twoMillionPointsRender() {
    MetricSeriesModel model;
    model.addRun({QStringLiteral("big"), QStringLiteral("long run"), QColor(44, 160, 44)});
    PlotWidget plot(&model, QStringLiteral("reward/alive"));
    showAndDraw(plot);

    // Arrive in live-sized batches of 100k points.
    const int total = 2'000'000, batch = 100'000;
    std::vector<MetricPoint> points(batch);
    for (int start = 0; start < total; start += batch) {
      for (int i = 0; i < batch; ++i) {
        const double s = start + i;
        points[i] = {s, std::floor(s / 500.0), s / 4000.0, std::sin(s / 5e4) + 0.3 * std::sin(s * 1.7)};
      }
      model.appendBatch(QStringLiteral("big"), QStringLiteral("reward/alive"), points);
    }
    QCOMPARE(model.series("big", "reward/alive")->size(), std::size_t(total));
    plot.replotNow();
    // The envelope hands QCustomPlot ~2 points per pixel column per trace, not millions.
    const std::size_t columns = std::size_t(plot.customPlot()->axisRect()->width());
    QVERIFY(plot.drawnPointCount() > 0);
    QVERIFY2(plot.drawnPointCount() <= 2 * (2 * columns + 2), qPrintable(QString::number(plot.drawnPointCount())));
    // The envelope reaches the true extremes of the series (≈ ±1.3).
    bool found = false;
    const QCPRange y = plot.customPlot()->graph(0)->getValueRange(found);
    QVERIFY(found);
    QVERIFY(y.upper > 1.2 && y.lower < -1.2);

    // Zoomed in, switched to wall time, smoothing changed: still fine.
    plot.customPlot()->xAxis->setRange(1e6, 1.01e6);
    plot.replotNow();
    plot.setXAxisMode(XAxisMode::WallTime);
    plot.setSmoothing(0.99);
    plot.replotNow();
    QVERIFY(plot.drawnPointCount() > 0);
  }
};

QTEST_MAIN(PlotWidgetTest)
#include "plot_widget_test.moc"
