// PlotPanel: one plot per key grouped by namespace, shared settings, key selection, a screenshot.
#include <QtTest>

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QSlider>
#include <QTreeWidget>
#include <cmath>
#include <random>

#include "screenshot_checks.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_controls_widget.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/plots/plot_widget.h"

using namespace dojo::widgets;

namespace {
// Three synthetic training runs as a PPO/SAC comparison would log them: per-episode rollout
// metrics and reward terms, per-update train stats, and an evaluation every 10k steps.
void fillSyntheticRuns(MetricSeriesModel& model) {
  struct RunSpec {
    const char* id;
    const char* name;
    double speed;  // how fast the return rises
    double noise;
  };
  const RunSpec specs[] = {
      {"ppo_s1", "PPO seed 1", 1.0, 12.0}, {"ppo_s2", "PPO seed 2", 0.8, 15.0}, {"sac_s1", "SAC seed 1", 1.6, 8.0}};
  std::mt19937 rng(42);
  for (const RunSpec& spec : specs) {
    model.addRun({spec.id, spec.name, QColor()});
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<MetricPoint> ret, len, success, alive, upright, loss, entropy, eval;
    double step = 0.0, wall = 0.0;
    for (int episode = 1; episode <= 600; ++episode) {
      // Episodes get longer as the policy improves (cart-pole style, capped at 500 steps).
      const double progress = 1.0 - std::exp(-spec.speed * step / 60000.0);
      const double length = std::clamp(20.0 + 480.0 * progress + 30.0 * noise(rng), 10.0, 500.0);
      step += length;
      wall += length / 900.0;
      const double e = episode;
      ret.push_back({step, e, wall, length * 0.98 + spec.noise * noise(rng)});
      len.push_back({step, e, wall, length});
      success.push_back({step, e, wall, std::clamp(progress + 0.1 * noise(rng), 0.0, 1.0)});
      alive.push_back({step, e, wall, length});
      upright.push_back({step, e, wall, 0.2 * length * progress + 3.0 * noise(rng)});
    }
    // One update per 2048 steps; one evaluation per 10k steps.
    for (double s = 2048.0; s <= step; s += 2048.0) {
      const double frac = s / step;
      loss.push_back({s, 600.0 * frac, wall * frac, 0.5 * std::exp(-3.0 * frac) + 0.02 * std::abs(noise(rng))});
      entropy.push_back({s, 600.0 * frac, wall * frac, 0.69 - 0.5 * frac + 0.01 * noise(rng)});
    }
    for (double s = 10000.0; s <= step; s += 10000.0) {
      const double frac = s / step;
      eval.push_back({s, 600.0 * frac, wall * frac, 500.0 * (1.0 - std::exp(-spec.speed * s / 60000.0))});
    }
    model.appendBatch(spec.id, "rollout/ep_return", ret);
    model.appendBatch(spec.id, "rollout/ep_length", len);
    model.appendBatch(spec.id, "rollout/success_rate", success);
    model.appendBatch(spec.id, "reward/alive", alive);
    model.appendBatch(spec.id, "reward/upright", upright);
    model.appendBatch(spec.id, "train/policy_loss", loss);
    model.appendBatch(spec.id, "train/entropy", entropy);
    model.appendBatch(spec.id, "eval/mean_return", eval);
  }
  model.addEvent("ppo_s1", {60000.0, 67.0, "lr", "learning_rate 3e-4 → 1e-3"});
  model.addEvent("sac_s1", {120000.0, 133.0, "push", "perturbation: push 20 N"});
}
}  // namespace

class PlotPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void onePlotPerKeyInGroupOrder() {
    MetricSeriesModel model;
    PlotPanel panel(&model);
    QVERIFY(panel.shownKeys().isEmpty());
    fillSyntheticRuns(model);
    QCOMPARE(panel.shownKeys(),
             (QStringList{"rollout/ep_length", "rollout/ep_return", "rollout/success_rate", "reward/alive",
                          "reward/upright", "train/entropy", "train/policy_loss", "eval/mean_return"}));
    QCOMPARE(panel.shownPlots().size(), 8);
    QCOMPARE(panel.plotForKey("eval/mean_return")->metricKey(), QStringLiteral("eval/mean_return"));
    QVERIFY(panel.plotForKey("nope") == nullptr);
    // The key tree has one checkable parent per group.
    QCOMPARE(panel.keyTree()->topLevelItemCount(), 4);
    QCOMPARE(panel.keyTree()->topLevelItem(1)->text(0), QStringLiteral("Reward"));
    QCOMPARE(panel.keyTree()->topLevelItem(1)->childCount(), 2);

    // A key logged later gets its own plot and section.
    model.appendBatch("ppo_s1", "time/fps", std::vector<MetricPoint>{{1, 0, 1, 900}});
    QCOMPARE(panel.shownPlots().size(), 9);
    QCOMPARE(panel.keyTree()->topLevelItemCount(), 5);
  }

  void settingsAreSharedByAllPlots() {
    MetricSeriesModel model;
    fillSyntheticRuns(model);
    PlotPanel panel(&model);
    QSignalSpy changed(&panel, &PlotPanel::settingsChanged);

    // The shared controls drive every plot.
    panel.controls()->smoothingSlider()->setValue(900);
    panel.controls()->xModeCombo()->setCurrentIndex(2);
    panel.controls()->logCheck()->setChecked(true);
    QCOMPARE(changed.count(), 3);
    for (PlotWidget* plot : panel.shownPlots()) {
      QCOMPARE(plot->settings().smoothing, 0.9);
      QCOMPARE(plot->settings().xMode, XAxisMode::WallTime);
      QVERIFY(plot->settings().logY);
    }
    // And setSettings updates the controls.
    panel.setSettings({0.25, XAxisMode::Episodes, false});
    QCOMPARE(panel.controls()->smoothingSlider()->value(), 250);
    QCOMPARE(panel.controls()->xModeCombo()->currentText(), QStringLiteral("Episodes"));
    QCOMPARE(panel.plotForKey("train/entropy")->settings().xMode, XAxisMode::Episodes);
  }

  void keySelection() {
    MetricSeriesModel model;
    fillSyntheticRuns(model);
    PlotPanel panel(&model);
    panel.resize(1200, 900);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));

    // Unticking a key in the tree hides its plot; ticking brings it back.
    QTreeWidgetItem* reward = panel.keyTree()->topLevelItem(1);
    QTreeWidgetItem* alive = reward->child(0);
    QCOMPARE(alive->data(0, Qt::UserRole + 1).toString(), QStringLiteral("reward/alive"));
    alive->setCheckState(0, Qt::Unchecked);
    QVERIFY(!panel.isKeyShown("reward/alive"));
    QVERIFY(!panel.plotForKey("reward/alive")->isVisible());
    QCOMPARE(panel.shownPlots().size(), 7);
    // Unticking the whole group hides all of its keys.
    reward->setCheckState(0, Qt::Unchecked);
    QVERIFY(!panel.isKeyShown("reward/upright"));
    QCOMPARE(panel.shownPlots().size(), 6);
    reward->setCheckState(0, Qt::Checked);
    QCOMPARE(panel.shownPlots().size(), 8);
    QVERIFY(panel.plotForKey("reward/alive")->isVisible());

    // The API does the same and keeps the tree in step.
    panel.setShownKeys({"rollout/ep_return", "eval/mean_return"});
    QCOMPARE(panel.shownKeys(), (QStringList{"rollout/ep_return", "eval/mean_return"}));
    QCOMPARE(panel.keyTree()->topLevelItem(0)->checkState(0), Qt::PartiallyChecked);
    QCOMPARE(panel.currentPlot()->metricKey(), QStringLiteral("rollout/ep_return"));
    // A plot is selected by its metric key; exports then act on it.
    QVERIFY(panel.selectPlot("eval/mean_return"));
    QCOMPARE(panel.currentPlot()->metricKey(), QStringLiteral("eval/mean_return"));
    QVERIFY(!panel.selectPlot("nope"));
    // The key list folds away through the API as through its button.
    QVERIFY(panel.isKeyListVisible());
    panel.setKeyListVisible(false);
    QVERIFY(!panel.isKeyListVisible() && !panel.keyTree()->isVisible());
    panel.setKeyListVisible(true);
    QVERIFY(panel.keyTree()->isVisible());
    panel.setColumns(1);
    QCOMPARE(panel.columns(), 1);

    // Keys logged later can start hidden.
    panel.setNewKeysShown(false);
    model.appendBatch("ppo_s1", "train/clip_fraction", std::vector<MetricPoint>{{2048, 4, 2, 0.1}});
    QVERIFY(panel.plotForKey("train/clip_fraction") != nullptr);
    QVERIFY(!panel.isKeyShown("train/clip_fraction"));
  }

  void screenshotOfAPanelWithThreeRuns() {
    MetricSeriesModel model;
    fillSyntheticRuns(model);
    PlotPanel panel(&model);
    panel.setSettings({0.8, XAxisMode::Steps, false});
    panel.resize(1400, 1480);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    for (PlotWidget* plot : panel.shownPlots()) plot->replotNow();
    QCoreApplication::processEvents();

    // Hover one plot so the read-out shows in the picture.
    PlotWidget* returns = panel.plotForKey("rollout/ep_return");
    const QRect rect = returns->customPlot()->axisRect()->rect();
    returns->showReadoutAt(QPointF(rect.left() + rect.width() * 0.55, rect.top() + rect.height() * 0.3));
    QVERIFY(!returns->readoutText().isEmpty());
    QVERIFY(returns->markerCount() == 2);

    const QImage image = panel.grab().toImage();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), panel.size() * panel.devicePixelRatio());
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QStringLiteral(DOJO_ARTIFACT_DIR "/plot_panel.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    // The picture is not blank: every plot drew each run's curve inside its axis rect, and the
    // three-run legends sit outside the data.
    for (PlotWidget* plot : panel.shownPlots()) {
      const QString curves = dojo::widgets_test::checkPlotCurves(*plot, image, &panel);
      QVERIFY2(curves.isEmpty(), qPrintable(curves));
      QVERIFY(plot->isLegendShown());
      QVERIFY(!plot->customPlot()->legend->outerRect().intersects(plot->customPlot()->axisRect()->rect()));
    }
  }
};

QTEST_MAIN(PlotPanelTest)
#include "plot_panel_test.moc"
