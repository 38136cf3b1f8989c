// The screenshot checks themselves: each passes on a real picture and fails on a blank one, so a
// screenshot test that grabs an empty viewport or a plot without curves cannot pass.
#include <QtTest>

#include <QPainter>
#include <random>

#include "screenshot_checks.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_widget.h"

using namespace dojo::widgets_test;
using dojo::widgets::MetricPoint;
using dojo::widgets::MetricSeriesModel;
using dojo::widgets::PlotWidget;

namespace {

// A grey gradient with coloured shapes, as a rendered scene would look.
QImage scenePicture() {
  QImage image(320, 200, QImage::Format_RGB32);
  QPainter painter(&image);
  QLinearGradient sky(0, 0, 0, 200);
  sky.setColorAt(0, QColor(200, 210, 225));
  sky.setColorAt(1, QColor(90, 95, 100));
  painter.fillRect(image.rect(), sky);
  painter.setBrush(QColor(220, 80, 40));
  painter.drawEllipse(QRect(40, 60, 80, 80));
  painter.setBrush(QColor(40, 160, 90));
  painter.drawRect(QRect(180, 90, 90, 60));
  return image;
}

// A model with one run of a rising curve.
void fillOneRun(MetricSeriesModel& model, const QColor& colour) {
  model.addRun({QStringLiteral("a"), QStringLiteral("run a"), colour});
  std::vector<MetricPoint> points;
  for (int i = 0; i < 200; ++i) points.push_back({i * 100.0, double(i), i * 0.1, std::sqrt(double(i))});
  model.appendBatch(QStringLiteral("a"), QStringLiteral("rollout/ep_return"), points);
}

}  // namespace

class ScreenshotChecksTest : public QObject {
  Q_OBJECT

 private slots:
  void notBlankFailsOnABlankImage() {
    QImage blank(320, 200, QImage::Format_RGB32);
    blank.fill(QColor(40, 40, 48));
    const QString onBlank = checkNotBlank(blank, blank.rect());
    QVERIFY(!onBlank.isEmpty());
    QVERIFY2(onBlank.contains("1 colours"), qPrintable(onBlank));
    // A few stray pixels are not a picture either.
    for (int i = 0; i < 30; ++i) blank.setPixelColor(i * 7, 10, QColor::fromHsv(i * 12, 255, 255));
    QVERIFY(!checkNotBlank(blank, blank.rect()).isEmpty());

    const QImage scene = scenePicture();
    const QString onScene = checkNotBlank(scene, scene.rect());
    QVERIFY2(onScene.isEmpty(), qPrintable(onScene));
    // Only the region counts: an empty corner of a real picture is still blank.
    QImage framed(640, 200, QImage::Format_RGB32);
    framed.fill(Qt::white);
    QPainter(&framed).drawImage(0, 0, scene);
    QVERIFY(checkNotBlank(framed, QRect(0, 0, 320, 200)).isEmpty());
    QVERIFY(!checkNotBlank(framed, QRect(320, 0, 320, 200)).isEmpty());
  }

  void curveDrawnFailsWithoutTheCurveColour() {
    const QColor colour(31, 119, 180);
    QImage image(300, 200, QImage::Format_RGB32);
    image.fill(Qt::white);
    QVERIFY(!checkCurveDrawn(image, image.rect(), colour).isEmpty());
    // A line of another colour does not count; one of the run colour does.
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(255, 127, 14), 1.8));
    painter.drawLine(10, 190, 290, 20);
    QVERIFY(!checkCurveDrawn(image, image.rect(), colour).isEmpty());
    painter.setPen(QPen(colour, 1.8));
    painter.drawLine(10, 20, 290, 190);
    painter.end();
    const QString drawn = checkCurveDrawn(image, image.rect(), colour);
    QVERIFY2(drawn.isEmpty(), qPrintable(drawn));
    // Outside the data area it does not count.
    QVERIFY(!checkCurveDrawn(image, QRect(0, 0, 8, 8), colour).isEmpty());
  }

  void plotCurvesPassOnAPlotAndFailOnABlankGrab() {
    MetricSeriesModel model;
    fillOneRun(model, QColor(31, 119, 180));
    PlotWidget plot(&model, QStringLiteral("rollout/ep_return"));
    plot.resize(480, 320);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replotNow();
    const QImage image = plot.grab().toImage();
    const QString drawn = checkPlotCurves(plot, image, &plot);
    QVERIFY2(drawn.isEmpty(), qPrintable(drawn));

    // The same plot against a blank picture of its size fails.
    QImage blank(image.size(), QImage::Format_RGB32);
    blank.fill(Qt::white);
    QVERIFY(!checkPlotCurves(plot, blank, &plot).isEmpty());

    // A plot whose run logged nothing for its key fails too.
    PlotWidget empty(&model, QStringLiteral("rollout/ep_length"));
    empty.resize(480, 320);
    empty.show();
    QVERIFY(QTest::qWaitForWindowExposed(&empty));
    empty.replotNow();
    const QString onEmpty = checkPlotCurves(empty, empty.grab().toImage(), &empty);
    QVERIFY2(onEmpty.contains("no data"), qPrintable(onEmpty));
  }

  void plotsScrolledAwayAreNotChecked() {
    // A plot taller than the frame that holds it: its axis rect is not wholly on screen.
    MetricSeriesModel model;
    fillOneRun(model, QColor(31, 119, 180));
    QWidget frame;
    frame.resize(480, 120);
    PlotWidget plot(&model, QStringLiteral("rollout/ep_return"), &frame);
    plot.setGeometry(0, 0, 480, 320);
    frame.show();
    QVERIFY(QTest::qWaitForWindowExposed(&frame));
    plot.replotNow();
    QVERIFY(!plotDataVisibleIn(plot, &frame));
    frame.resize(480, 320);
    QVERIFY(plotDataVisibleIn(plot, &frame));
    plot.hide();
    QVERIFY(visibleRectIn(&plot, &frame).isEmpty());
  }

  void savedScreenshotsReadBack() {
    QTemporaryDir dir;
    const QImage scene = scenePicture();
    QVERIFY(saveScreenshot(scene, dir.filePath("shots/scene.png")).isEmpty());
    QVERIFY(!saveScreenshot(scene, QStringLiteral("/proc/nope/scene.png")).isEmpty());
  }
};

QTEST_MAIN(ScreenshotChecksTest)
#include "screenshot_checks_test.moc"
