// The study browser (offscreen): a generated two-cell study folder opens with one table row per
// aggregate.csv row and the right columns; selecting a row puts its mean curve (with its band) in
// the Curves plot; the CSV export carries the aggregate's numbers; sorting is numeric; a corrupt
// aggregate.csv or a missing study.json shows a message naming the file instead of crashing.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include "screenshot_checks.h"
#include "test_files.h"
#include "widgets/plots/metric_series_model.h"
#include "widgets/plots/plot_panel.h"
#include "widgets/study/curve_plot_widget.h"
#include "widgets/study/study_browser_widget.h"
#include "widgets/study/study_table_model.h"

using dojo::widgets::StudyBrowserWidget;

namespace {

// A finished study of 2 cells × 2 seeds with one metric, as the study runner writes it.
void writeTinyStudy(const QString& dir) {
  writeText(dir + "/study.json",
            R"({"name":"tiny","study_file":"/x/tiny.yaml","jobs":1,"total":4,"finished":4,"failed":0,)"
            R"("cells":[{"name":"a","scene":"maze","algorithm":"dqn","levels":{"method":"a"}},)"
            R"({"name":"b","scene":"maze","algorithm":"random","levels":{"method":"b"}}],)"
            R"("runs":[{"cell":"a","seed":1,"folder":"runs/a/seed1","status":"finished","wall_time":1.5},)"
            R"({"cell":"a","seed":2,"folder":"runs/a/seed2","status":"finished","wall_time":2.5},)"
            R"({"cell":"b","seed":1,"folder":"runs/b/seed1","status":"finished","wall_time":0.25},)"
            R"({"cell":"b","seed":2,"folder":"runs/b/seed2","status":"running","wall_time":0.5}]})");
  writeText(dir + "/aggregate.csv",
            "cell,method,runs,goals_mean,goals_pm,goals_n\n"
            "a,a,2,12.5,3,2\n"
            "b,b,1,40,0,1\n");
  writeText(dir + "/curves/a.csv", "step,mean,lo,hi,n\n100,5,4,6,2\n200,7,6,8,2\n300,9,8.5,9.5,2\n");
  writeText(dir + "/curves/b.csv", "step,mean,lo,hi,n\n100,2,2,2,1\n");
}

}  // namespace

class StudyBrowserTest : public QObject {
  Q_OBJECT

 private slots:
  void tableMatchesAggregate() {
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    StudyBrowserWidget browser;
    QVERIFY2(browser.openStudy(dir.path()), qPrintable(browser.errorText()));
    // Rows: the aggregate's cells; columns: cell, method, runs, goals, compute.
    QAbstractItemModel* model = browser.tableView()->model();
    QCOMPARE(model->rowCount(), 2);
    QCOMPARE(model->columnCount(), 5);
    QCOMPARE(model->headerData(1, Qt::Horizontal).toString(), QString("method"));
    QVERIFY(model->headerData(3, Qt::Horizontal).toString().startsWith("goals"));
    QCOMPARE(model->index(0, 0).data().toString(), QString("a"));
    QCOMPARE(model->index(0, 2).data().toString(), QString("2 / 2"));
    QCOMPARE(model->index(1, 2).data().toString(), QString("1 / 2"));
    QCOMPARE(model->index(0, 3).data().toString(), QString("12.5 ± 3"));
    QCOMPARE(model->index(0, 4).data().toString(), QString("4.0"));
  }

  void sortingIsNumeric() {
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    StudyBrowserWidget browser;
    QVERIFY(browser.openStudy(dir.path()));
    browser.tableView()->sortByColumn(3, Qt::DescendingOrder);
    QCOMPARE(browser.tableView()->model()->index(0, 0).data().toString(), QString("b"));
    browser.tableView()->sortByColumn(3, Qt::AscendingOrder);
    QCOMPARE(browser.tableView()->model()->index(0, 0).data().toString(), QString("a"));
  }

  void selectingARowPlotsItsCurve() {
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    StudyBrowserWidget browser;
    QVERIFY(browser.openStudy(dir.path()));
    QSignalSpy spy(&browser, &StudyBrowserWidget::selectionChanged);
    QCOMPARE(browser.curvePlot()->curves().size(), std::size_t{0});
    browser.selectCells({"a"});
    QCOMPARE(browser.selectedCells(), QStringList{"a"});
    QVERIFY(spy.count() >= 1);
    const auto& curves = browser.curvePlot()->curves();
    QCOMPARE(curves.size(), std::size_t{1});
    QCOMPARE(curves[0].name, QString("a"));
    QCOMPARE(curves[0].y, (std::vector<double>{5, 7, 9}));
    QCOMPARE(curves[0].hi, (std::vector<double>{6, 8, 9.5}));
    // The mean line plus the two band edges.
    QCOMPARE(browser.curvePlot()->customPlot()->graphCount(), 3);
    browser.selectCells({"a", "b"});
    QCOMPARE(browser.curvePlot()->curves().size(), std::size_t{2});
  }

  void exportsTheTable() {
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    StudyBrowserWidget browser;
    QVERIFY(browser.openStudy(dir.path()));
    const QStringList lines = browser.tableCsv().split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    QCOMPARE(lines[0], QString("cell,method,finished,planned,goals_mean,goals_pm,goals_n,compute_s"));
    QCOMPARE(lines[1], QString("a,a,2,2,12.5,3,2,4"));
    QCOMPARE(lines[2], QString("b,b,1,2,40,0,1,0.75"));
    const QString path = dir.filePath("table.csv");
    QVERIFY(browser.saveTable(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(file.readAll()), browser.tableCsv());
    QVERIFY(browser.tableMarkdown().contains("| a | a | 2 / 2 | 12.5 ± 3 | 4.0 |"));
    // The plot exports too.
    browser.selectCells({"a"});
    QVERIFY(browser.curvePlot()->csvText().startsWith("curve,x,y,lo,hi\na,100,5,4,6\n"));
    QVERIFY(browser.curvePlot()->saveImage(dir.filePath("curves.png"), dojo::widgets::ImageFormat::Png, 400, 300));
    const QImage curves(dir.filePath("curves.png"));
    QCOMPARE(curves.size(), QSize(400, 300));
    const QString shown = dojo::widgets_test::checkNotBlank(curves, curves.rect(), 8, 0.01);
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
  }

  void openRunPlotsLoadsTheSelectedCellsRuns() {
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    writeText(dir.filePath("runs/a/seed1/metrics.csv"),
              "step,episode,behaviour,agent,return,length,success,wall_time\n10,1,agent,0,1,10,1,0.1\n30,2,agent,0,1,"
              "20,1,0.2\n");
    StudyBrowserWidget browser;
    QVERIFY(browser.openStudy(dir.path()));
    QVERIFY(browser.openSelectedRunPlots() == nullptr);  // nothing selected
    browser.selectCells({"a"});
    QWidget* window = browser.openSelectedRunPlots();
    QVERIFY(window);
    auto* panel = window->findChild<dojo::widgets::PlotPanel*>();
    QVERIFY(panel && panel->model());
    QCOMPARE(panel->model()->runIds(), QStringList{"a/seed1"});
    window->close();
  }

  void corruptAggregateShowsTheFile() {
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    writeText(dir.filePath("aggregate.csv"), "cell,method,runs,goals_mean,goals_pm,goals_n\na,a,2,not_a_number,3\n");
    StudyBrowserWidget browser;
    QVERIFY(!browser.openStudy(dir.path()));
    QVERIFY2(browser.errorText().contains("aggregate.csv"), qPrintable(browser.errorText()));
  }

  void missingOrBrokenStudyJsonIsReported() {
    QTemporaryDir dir;
    StudyBrowserWidget browser;
    QVERIFY(!browser.openStudy(dir.path()));
    QVERIFY(browser.errorText().contains("study.json"));
    writeText(dir.filePath("study.json"), "{\"cells\": [");
    QVERIFY(!browser.reload());
    QVERIFY(browser.errorText().contains("study.json"));
  }

  void runningStudyRefreshes() {
    // A study without aggregate.csv yet lists its cells; once the file appears a reload fills it in.
    QTemporaryDir dir;
    writeTinyStudy(dir.path());
    QFile::remove(dir.filePath("aggregate.csv"));
    StudyBrowserWidget browser;
    QVERIFY(browser.openStudy(dir.path()));
    QCOMPARE(browser.tableView()->model()->rowCount(), 2);
    QCOMPARE(browser.tableView()->model()->columnCount(), 4);
    writeText(dir.filePath("aggregate.csv"),
              "cell,method,runs,goals_mean,goals_pm,goals_n\na,a,2,1,0,2\nb,b,1,2,0,1\n");
    QVERIFY(browser.reload());
    QCOMPARE(browser.tableView()->model()->columnCount(), 5);
  }
};

QTEST_MAIN(StudyBrowserTest)
#include "study_browser_test.moc"
