// The sweep window (offscreen): a sweep folder's state fills the trials table (one row per trial,
// a column per parameter, retries named), the optimization history (complete and pruned dots, the
// best-so-far line), the parameter scatter (numeric and categorical) and the importance bars;
// the chart exports as PNG; a trial opens as a run through the handler; a folder without
// sweep.json is refused with a message; a malformed state file is an error, not a crash.

#include <QtTest>

#include <QComboBox>
#include <QLabel>
#include <QTableWidget>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include "app/studio/sweep_window.h"
#include "sweep_test_state.h"

using dojo::app::SweepWindow;

class StudioSweepWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void stateFillsTableAndPlots() {
    QTemporaryDir dir;
    writeTinySweepState(dir.path());
    dojo::app::SweepState state;
    QString error;
    QVERIFY2(dojo::app::readSweepState(dir.path() + "/sweep_state.json", state, error), qPrintable(error));
    SweepWindow window;
    window.setRefreshInterval(0);
    window.showState(state);

    // Table: trial, state, value, duration + two parameters; the retry is named.
    QTableWidget* table = window.trialsTable();
    QCOMPARE(table->rowCount(), 5);
    QCOMPARE(table->columnCount(), 6);
    QCOMPARE(table->item(4, 1)->text(), QString("COMPLETE (retry of 2)"));
    QCOMPARE(table->item(3, 2)->text(), QString("90"));
    QCOMPARE(table->horizontalHeaderItem(5)->text(), QString("algorithm.learning_rate"));

    // History: 3 complete dots, 1 pruned dot, best so far 40.5 → 90 → 90.
    QCustomPlot* history = window.historyPlot();
    QCOMPARE(history->graphCount(), 3);
    QCOMPARE(history->graph(0)->data()->size(), 3);
    QCOMPARE(history->graph(1)->data()->size(), 1);
    QCOMPARE(history->graph(2)->data()->size(), 3);
    QCOMPARE((history->graph(2)->data()->end() - 1)->value, 90.0);

    // Scatter: numeric learning rate, then the categorical activation in two columns.
    window.scatterParam()->setCurrentText("algorithm.learning_rate");
    QCOMPARE(window.scatterPlot()->graph(0)->data()->size(), 3);
    window.scatterParam()->setCurrentText("algorithm.activation_fn");
    QCOMPARE(window.scatterPlot()->graph(0)->data()->size(), 3);
    QVERIFY(window.scatterPlot()->graph(0)->data()->begin()->key >= 0.0);

    // Importances: two bars, the largest on top; PNG export.
    QCOMPARE(window.importancePlot()->plottableCount(), 1);
    auto* bars = qobject_cast<QCPBars*>(window.importancePlot()->plottable(0));
    QVERIFY(bars);
    QCOMPARE(bars->data()->size(), 2);
    const QString png = dir.path() + "/importances.png";
    QVERIFY(window.exportImportances(png));
    QVERIFY(QFileInfo(png).size() > 1000);
  }

  void trialOpensAsRun() {
    QTemporaryDir dir;
    writeTinySweepState(dir.path());
    QDir().mkpath(dir.path() + "/trials/0000");
    SweepWindow window;
    QString opened;
    window.setOpenRunHandler([&](const QString& run) { opened = run; });
    QVERIFY(window.openSweep(dir.path()));
    window.setRefreshInterval(0);
    window.trialsTable()->selectRow(0);
    QCOMPARE(window.selectedTrial(), 0);
    QMetaObject::invokeMethod(window.trialsTable(), "cellDoubleClicked", Q_ARG(int, 0), Q_ARG(int, 0));
    QCOMPARE(opened, dir.path() + "/trials/0000");
  }

  void badFoldersAreRefused() {
    QTemporaryDir dir;
    SweepWindow window;
    QVERIFY(!window.openSweep(dir.path()));
    writeText(dir.path() + "/sweep_state.json", "{not json");
    dojo::app::SweepState state;
    QString error;
    QVERIFY(!dojo::app::readSweepState(dir.path() + "/sweep_state.json", state, error));
    QVERIFY(error.contains("sweep_state.json"));
  }
};

QTEST_MAIN(StudioSweepWindowTest)
#include "studio_sweep_window_test.moc"
