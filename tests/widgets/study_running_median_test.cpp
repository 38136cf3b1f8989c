// The steps-to-goal math: trailing running median, even grid, step-function sampling and the
// point-wise reduction over seeds, against hand-computed values.

#include <QtTest>

#include <cmath>

#include "widgets/study/running_median.h"

using namespace dojo::widgets;

class RunningMedianTest : public QObject {
  Q_OBJECT

 private slots:
  void medianOfOddAndEvenCounts() {
    const std::vector<double> odd{5, 1, 3};
    const std::vector<double> even{4, 1, 3, 10};
    QCOMPARE(medianOf(odd), 3.0);
    QCOMPARE(medianOf(even), 3.5);
    QVERIFY(std::isnan(medianOf(std::vector<double>{})));
  }

  void runningMedianUsesTheTrailingWindow() {
    const std::vector<double> values{10, 2, 8, 4, 6, 100};
    // Window 3: [10] [10,2] [10,2,8] [2,8,4] [8,4,6] [4,6,100].
    QCOMPARE(runningMedian(values, 3), (std::vector<double>{10, 6, 8, 4, 6, 6}));
    // Window 1 is the identity; a window longer than the data is the expanding median.
    QCOMPARE(runningMedian(values, 1), values);
    QCOMPARE(runningMedian(values, 100).back(), 7.0);
    QCOMPARE(runningMedian(values, 0), values);
  }

  void gridAndStepSampling() {
    QCOMPARE(evenGrid(100, 4), (std::vector<double>{25, 50, 75, 100}));
    QVERIFY(evenGrid(0, 4).empty());
    const std::vector<double> xs{30, 50, 90};
    const std::vector<double> ys{1, 2, 3};
    const std::vector<double> grid{25, 50, 75, 100};
    const std::vector<double> sampled = sampleStepFunction(xs, ys, grid);
    QVERIFY(std::isnan(sampled[0]));
    QCOMPARE(sampled[1], 2.0);
    QCOMPARE(sampled[2], 2.0);
    QCOMPARE(sampled[3], 3.0);
  }

  void reductionOverSeedsSkipsMissingValues() {
    const double nan = std::nan("");
    const std::vector<std::vector<double>> curves{{1, 10, nan}, {3, 20, nan}, {nan, 60, nan}};
    const ReducedCurve median = reduceOverSeeds(curves, SeedReduction::Median);
    QCOMPARE(median.centre[0], 2.0);
    QCOMPARE(median.centre[1], 20.0);
    QVERIFY(std::isnan(median.centre[2]));
    QCOMPARE(median.n, (std::vector<int>{2, 3, 0}));
    QCOMPARE(median.lo[1], 10.0);
    QCOMPARE(median.hi[1], 60.0);
    const ReducedCurve mean = reduceOverSeeds(curves, SeedReduction::Mean);
    QCOMPARE(mean.centre[1], 30.0);
  }
};

QTEST_MAIN(RunningMedianTest)
#include "study_running_median_test.moc"
