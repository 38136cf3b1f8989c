// Data side of the plot panel: debiased EMA, min/max trees, envelope decimation, the series model.
#include <QSignalSpy>
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "widgets/plots/ema_smoother.h"
#include "widgets/plots/envelope_decimation.h"
#include "widgets/plots/metric_key.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/min_max_pyramid.h"
#include "widgets/plots/smoothed_trace.h"

using namespace dojo::widgets;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// n points of a noisy random walk at irregular, increasing x.
void randomWalk(std::size_t n, unsigned seed, std::vector<double>& x, std::vector<double>& y) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.1, 2.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  x.resize(n);
  y.resize(n);
  double xi = 0.0, yi = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    xi += step(rng);
    yi += noise(rng);
    x[i] = xi;
    y[i] = (i % 997 == 0) ? yi + 50.0 : yi;  // occasional spikes the envelope must keep
  }
}

// Which bucket the decimator puts x in: the number of inner bucket edges at or below x.
int bucketOf(double x, double lo, double hi, int columns) {
  const double width = (hi - lo) / columns;
  int c = 0;
  while (c + 1 < columns && x >= lo + width * (c + 1)) ++c;
  return c;
}

// Points with step i, episode i / 10, wall time i / 100 and value f(i).
std::vector<MetricPoint> ramp(int from, int to, double scale = 1.0) {
  std::vector<MetricPoint> points;
  for (int i = from; i < to; ++i) points.push_back({double(i), double(i / 10), i / 100.0, scale * i});
  return points;
}
}  // namespace

class PlotDataTest : public QObject {
  Q_OBJECT

 private slots:
  void emaMatchesHandComputedDebiasedValues() {
    // w = 0.5 over 1, 2, 3: (Σ w^(n-k)·y_k) / (Σ w^(n-k)) = 1, 5/3, 17/7.
    const std::vector<double> in{1.0, 2.0, 3.0};
    const std::vector<double> out = debiasedEma(in, 0.5);
    QCOMPARE(out.size(), std::size_t(3));
    QVERIFY(std::abs(out[0] - 1.0) < 1e-12);
    QVERIFY(std::abs(out[1] - 5.0 / 3.0) < 1e-12);
    QVERIFY(std::abs(out[2] - 17.0 / 7.0) < 1e-12);

    // w = 0.9 over 10, 0: the first output is not pulled toward 0; the second is 0.9 / 0.19.
    const std::vector<double> out2 = debiasedEma(std::vector<double>{10.0, 0.0}, 0.9);
    QVERIFY(std::abs(out2[0] - 10.0) < 1e-12);
    QVERIFY(std::abs(out2[1] - 90.0 / 19.0) < 1e-12);

    // w = 0 is the identity.
    const std::vector<double> out3 = debiasedEma(std::vector<double>{3.0, -1.0, 7.5}, 0.0);
    QCOMPARE(out3, (std::vector<double>{3.0, -1.0, 7.5}));
  }

  void emaPassesNonFiniteValuesThroughWithoutCountingThem() {
    const std::vector<double> out = debiasedEma(std::vector<double>{1.0, kNaN, 3.0}, 0.5);
    QVERIFY(std::abs(out[0] - 1.0) < 1e-12);
    QVERIFY(std::isnan(out[1]));
    QVERIFY(std::abs(out[2] - 7.0 / 3.0) < 1e-12);  // (0.5·1 + 3) / 1.5
  }

  void emaOfAConstantIsThatConstant() {
    const std::vector<double> out = debiasedEma(std::vector<double>(500, 4.25), 0.999);
    for (double v : out) QVERIFY(std::abs(v - 4.25) < 1e-9);
  }

  void pyramidQueriesMatchBruteForceWhileGrowing() {
    std::vector<double> x, y;
    randomWalk(20000, 7, x, y);
    y[123] = kNaN;
    y[5000] = std::numeric_limits<double>::infinity();
    MinMaxPyramid pyramid;
    std::mt19937 rng(3);
    // Grow in uneven chunks, as live batches arrive, and check random ranges each time.
    std::size_t size = 0;
    for (std::size_t chunk : {1u, 15u, 16u, 300u, 4097u, 15571u}) {
      size += chunk;
      pyramid.extend(std::span<const double>(y.data(), size));
      QCOMPARE(pyramid.size(), size);
      for (int q = 0; q < 200; ++q) {
        std::uniform_int_distribution<std::size_t> pick(0, size);
        std::size_t a = pick(rng), b = pick(rng);
        if (a > b) std::swap(a, b);
        const RangeExtremes ext = pyramid.query(y, a, b);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t i = a; i < b; ++i)
          if (std::isfinite(y[i])) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
        if (a == b) {
          QCOMPARE(ext.minIndex, RangeExtremes::kNone);
          continue;
        }
        QVERIFY(ext.minIndex >= a && ext.minIndex < b);
        QVERIFY(ext.maxIndex >= a && ext.maxIndex < b);
        QCOMPARE(y[ext.minIndex], lo);
        QCOMPARE(y[ext.maxIndex], hi);
      }
    }
  }

  void decimationKeepsMinAndMaxOfEveryBucket() {
    std::vector<double> x, y;
    randomWalk(100000, 11, x, y);
    MinMaxPyramid pyramid;
    pyramid.rebuild(y);
    const int columns = 300;
    // A zoomed window in the middle and the full range.
    for (auto [lo, hi] : {std::pair{x[20000], x[70000]}, std::pair{x.front(), x.back()}}) {
      Polyline line;
      decimateEnvelope(x, y, pyramid, lo, hi, columns, line);
      QVERIFY(line.x.size() <= 2 * std::size_t(columns) + 2);
      QVERIFY(line.x.size() >= std::size_t(columns));
      QVERIFY(std::is_sorted(line.x.begin(), line.x.end()));

      // Brute force: the extremes of each bucket must be among the output points.
      std::vector<double> bucketMin(columns, std::numeric_limits<double>::infinity());
      std::vector<double> bucketMax(columns, -std::numeric_limits<double>::infinity());
      std::vector<double> minX(columns), maxX(columns);
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] < lo || x[i] > hi) continue;
        const int c = bucketOf(x[i], lo, hi, columns);
        if (y[i] < bucketMin[c]) bucketMin[c] = y[i], minX[c] = x[i];
        if (y[i] > bucketMax[c]) bucketMax[c] = y[i], maxX[c] = x[i];
      }
      const auto contains = [&](double px, double py) {
        for (std::size_t i = 0; i < line.x.size(); ++i)
          if (line.x[i] == px && line.y[i] == py) return true;
        return false;
      };
      for (int c = 0; c < columns; ++c) {
        if (!std::isfinite(bucketMin[c])) continue;
        QVERIFY2(contains(minX[c], bucketMin[c]), qPrintable(QStringLiteral("min of bucket %1 missing").arg(c)));
        QVERIFY2(contains(maxX[c], bucketMax[c]), qPrintable(QStringLiteral("max of bucket %1 missing").arg(c)));
      }
      // The global spike (value + 50) must survive decimation.
      const double globalMax = *std::max_element(line.y.begin(), line.y.end());
      double expectedMax = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] >= lo && x[i] <= hi) expectedMax = std::max(expectedMax, y[i]);
      QVERIFY(globalMax >= expectedMax);
    }
  }

  void decimationKeepsEveryPointWhenThereAreFew() {
    const std::vector<double> x{0, 1, 2, 3, 4, 5}, y{5, 4, 3, 2, 1, 0};
    MinMaxPyramid pyramid;
    pyramid.rebuild(y);
    Polyline line;
    decimateEnvelope(x, y, pyramid, 1.5, 3.5, 100, line);
    // Points 2 and 3 are inside; 1 and 4 are the neighbours that carry the line to the edges.
    QCOMPARE(line.x, (std::vector<double>{1, 2, 3, 4}));
    QCOMPARE(line.y, (std::vector<double>{4, 3, 2, 1}));
  }

  void smoothedTraceIncrementalEqualsFullRecompute() {
    MetricSeries series;
    SmoothedTrace trace;
    trace.setSmoothing(0.95, series);
    // Appends in batches, syncing after each, as the GUI does.
    for (int batch = 0; batch < 20; ++batch) {
      series.append(ramp(batch * 37, (batch + 1) * 37, std::sin(batch) + 2.0));
      trace.sync(series);
    }
    const std::vector<double> full = debiasedEma(series.values(), 0.95);
    QCOMPARE(trace.size(), series.size());
    for (std::size_t i = 0; i < full.size(); ++i) QVERIFY(std::abs(trace.smoothed()[i] - full[i]) < 1e-9);
    QVERIFY(trace.rawPyramid().size() == series.size());
    QVERIFY(trace.minPositive() > 0.0);

    // A new weight recomputes everything.
    trace.setSmoothing(0.3, series);
    const std::vector<double> full2 = debiasedEma(series.values(), 0.3);
    for (std::size_t i = 0; i < full2.size(); ++i) QVERIFY(std::abs(trace.smoothed()[i] - full2[i]) < 1e-9);
  }

  void seriesKeepsThreeSortedXColumnsAndDropsBackwardSteps() {
    MetricSeries series;
    QCOMPARE(series.append(ramp(0, 100)), std::size_t(100));
    // Step 50 is behind step 99: dropped. An episode count going back is clamped.
    const std::vector<MetricPoint> late{{50, 1, 1, 0}, {200, 3, 0.5, 7}};
    QCOMPARE(series.append(late), std::size_t(1));
    QCOMPARE(series.droppedCount(), std::size_t(1));
    QCOMPARE(series.size(), std::size_t(101));
    QCOMPARE(series.x(XAxisMode::Steps).back(), 200.0);
    QCOMPARE(series.x(XAxisMode::Episodes).back(), 9.0);  // clamped to the previous maximum
    QCOMPARE(series.x(XAxisMode::WallTime).back(), 0.99);
    QCOMPARE(series.x(XAxisMode::Episodes)[55], 5.0);
    QCOMPARE(series.x(XAxisMode::WallTime)[55], 0.55);
    QCOMPARE(series.values().back(), 7.0);
    for (XAxisMode mode : {XAxisMode::Steps, XAxisMode::Episodes, XAxisMode::WallTime})
      QVERIFY(std::is_sorted(series.x(mode).begin(), series.x(mode).end()));
    QCOMPARE(nearestIndex(series.x(XAxisMode::Steps), 42.4), std::size_t(42));
    QCOMPARE(nearestIndex(series.x(XAxisMode::Steps), 1e9), std::size_t(100));
  }

  void modelAppendsCreatesRunsAndOrdersKeys() {
    MetricSeriesModel model;
    QSignalSpy keys(&model, &MetricSeriesModel::keyAdded);
    QSignalSpy appended(&model, &MetricSeriesModel::pointsAppended);
    QSignalSpy runs(&model, &MetricSeriesModel::runsChanged);
    model.addRun({QStringLiteral("ppo_1"), QStringLiteral("PPO seed 1"), QColor(Qt::red)});
    model.appendBatch(QStringLiteral("ppo_1"), QStringLiteral("train/value_loss"), ramp(0, 10));
    model.appendBatch(QStringLiteral("ppo_1"), QStringLiteral("eval/mean_return"), ramp(0, 3));
    model.appendBatch(QStringLiteral("ppo_1"), QStringLiteral("rollout/ep_return"), ramp(0, 10));
    model.appendBatch(QStringLiteral("ppo_1"), QStringLiteral("rollout/ep_return"), ramp(10, 25));
    // An unknown run is created with a palette colour and its id as name.
    model.appendBatch(QStringLiteral("sac_1"), QStringLiteral("reward/alive"), ramp(0, 5));
    model.appendBatch(QStringLiteral("sac_1"), QStringLiteral("time/fps"), ramp(0, 5));

    QCOMPARE(keys.count(), 5);
    QCOMPARE(appended.count(), 6);
    QVERIFY(runs.count() >= 2);
    QCOMPARE(model.keys(),
             (QStringList{"rollout/ep_return", "reward/alive", "train/value_loss", "eval/mean_return", "time/fps"}));
    QCOMPARE(model.runIds(), (QStringList{"ppo_1", "sac_1"}));
    QCOMPARE(model.runInfo("sac_1").displayName, QStringLiteral("sac_1"));
    QVERIFY(model.runInfo("sac_1").colour.isValid());
    QCOMPARE(model.runInfo("ppo_1").colour, QColor(Qt::red));
    QCOMPARE(model.series("ppo_1", "rollout/ep_return")->size(), std::size_t(25));
    QCOMPARE(model.series("ppo_1", "rollout/ep_return")->x(XAxisMode::Episodes)[24], 2.0);
    QVERIFY(model.series("sac_1", "rollout/ep_return") == nullptr);
    QCOMPARE(model.keysOfRun("sac_1"), (QStringList{"reward/alive", "time/fps"}));

    // Events are kept per run; removing a run removes the keys only it logged.
    model.addEvent("ppo_1", {1000, 12.5, "lr", "learning_rate 3e-4 → 1e-3"});
    QCOMPARE(model.events("ppo_1").size(), std::size_t(1));
    QCOMPARE(model.events("ppo_1")[0].tooltip, QStringLiteral("learning_rate 3e-4 → 1e-3"));
    QVERIFY(model.events("nobody").empty());
    model.removeRun("sac_1");
    QCOMPARE(model.keys(), (QStringList{"rollout/ep_return", "train/value_loss", "eval/mean_return"}));
    model.clear();
    QVERIFY(model.keys().isEmpty());
    QVERIFY(model.runIds().isEmpty());
  }

  void batchesFromATrainingThreadArriveOnTheGuiThread() {
    MetricSeriesModel model;
    QSignalSpy appended(&model, &MetricSeriesModel::pointsAppended);
    // A worker thread builds copies and queues them to the model's (GUI) thread, as a session callback would.
    std::thread worker([&model] {
      for (int b = 0; b < 5; ++b) {
        MetricBatch batch;
        batch.runId = QStringLiteral("live");
        batch.series.push_back({QStringLiteral("rollout/ep_return"), ramp(b * 10, b * 10 + 10)});
        batch.series.push_back({QStringLiteral("train/entropy"), ramp(b * 10, b * 10 + 2)});
        if (b == 3)
          batch.events.push_back({35.0, 0.35, QStringLiteral("lr"), QStringLiteral("learning_rate 3e-4 → 1e-3")});
        QMetaObject::invokeMethod(
            &model, [&model, batch] { model.appendBatch(batch); }, Qt::QueuedConnection);
      }
    });
    worker.join();
    QTRY_COMPARE(appended.count(), 10);
    QCOMPARE(model.series("live", "rollout/ep_return")->size(), std::size_t(50));
    QCOMPARE(model.series("live", "train/entropy")->size(), std::size_t(10));
    QCOMPARE(model.events("live").size(), std::size_t(1));
  }

  void modelIgnoresEmptyIds() {
    MetricSeriesModel model;
    QCOMPARE(model.appendBatch(QString(), "rollout/ep_return", ramp(0, 3)), std::size_t(0));
    QCOMPARE(model.appendBatch("run", QString(), ramp(0, 3)), std::size_t(0));
    model.addRun({});
    QVERIFY(model.runIds().isEmpty());
  }

  void metricKeyHelpers() {
    QCOMPARE(metricGroup("reward/alive"), QStringLiteral("reward"));
    QCOMPARE(metricGroup("loss"), QStringLiteral("other"));
    QCOMPARE(metricLeaf("train/policy_loss"), QStringLiteral("policy_loss"));
    QCOMPARE(metricGroupTitle("eval"), QStringLiteral("Eval"));
    QCOMPARE(metricFileStem("reward/dist to goal"), QStringLiteral("reward_dist_to_goal"));
    QVERIFY(metricKeyLess("rollout/z", "reward/a"));
    QVERIFY(metricKeyLess("eval/a", "time/a"));
  }
};

QTEST_GUILESS_MAIN(PlotDataTest)
#include "plot_data_test.moc"
