// The maze editor (offscreen): a click toggles a wall and undo/redo walk the history; a drag's
// edit moves a start; save then reload gives the same text; an edit that cuts the goal off shows
// the parser's message and blocks Save; a bad file opens with its line and column; a value map
// colours the floor and exports as CSV; the scene's bodies map back to cells.

#include <QtTest>

#include <QFile>
#include <QTemporaryDir>
#include <QUndoStack>

#include <cmath>

#include "app/studio/maze_editor_widget.h"

using dojo::app::MazeBodyRole;
using dojo::app::MazeEditGrid;
using dojo::app::MazeEditorWidget;

namespace {

constexpr const char* kSmall =
    "#####\n"
    "#S..#\n"
    "#.#.#\n"
    "#..G#\n"
    "#####\n";

QString readText(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

}  // namespace

class StudioMazeEditorTest : public QObject {
  Q_OBJECT

 private slots:
  void clickTogglesAndUndoRedo() {
    MazeEditorWidget editor;
    editor.setQuiet(true);
    editor.setText(kSmall);
    QVERIFY(editor.isValid());
    QVERIFY(!editor.isModified());
    editor.cellClicked(1, 2);  // free → wall
    QCOMPARE(editor.text().split('\n')[1], QString("#S#.#"));
    QVERIFY(editor.isModified());
    QVERIFY(editor.isValid());
    editor.cellClicked(2, 2);  // wall → free
    QCOMPARE(editor.text().split('\n')[2], QString("#...#"));
    QCOMPARE(editor.undoStack()->count(), 2);
    editor.undoStack()->undo();
    editor.undoStack()->undo();
    QCOMPARE(editor.text(), QString(kSmall));
    QVERIFY(!editor.isModified());
    editor.undoStack()->redo();
    QCOMPARE(editor.text().split('\n')[1], QString("#S#.#"));
    // Clicks on markers and outside the grid change nothing.
    editor.cellClicked(1, 1);
    editor.cellClicked(9, 9);
    QCOMPARE(editor.undoStack()->index(), 1);
    QCOMPARE(editor.undoStack()->count(), 2);
  }

  void dragMovesAStartOntoAFreeCell() {
    MazeEditorWidget editor;
    editor.setQuiet(true);
    editor.setText(kSmall);
    editor.moveMarker(1, 1, 1, 3);
    QCOMPARE(editor.text().split('\n')[1], QString("#..S#"));
    editor.moveMarker(1, 3, 2, 2);  // onto a wall: refused
    QCOMPARE(editor.text().split('\n')[1], QString("#..S#"));
    editor.undoStack()->undo();
    QCOMPARE(editor.text(), QString(kSmall));
  }

  void saveAndReloadGiveTheSameText() {
    QTemporaryDir dir;
    const QString path = dir.filePath("edited.txt");
    MazeEditorWidget editor;
    editor.setQuiet(true);
    editor.setText(kSmall);
    editor.cellClicked(2, 2);
    QVERIFY(editor.saveAs(path));
    QVERIFY(!editor.isModified());
    QCOMPARE(editor.filePath(), QFileInfo(path).absoluteFilePath());
    MazeEditorWidget reopened;
    reopened.setQuiet(true);
    QVERIFY(reopened.openFile(path));
    QCOMPARE(reopened.text(), editor.text());
    QCOMPARE(readText(path), editor.text());
  }

  void invalidEditBlocksSave() {
    QTemporaryDir dir;
    const QString path = dir.filePath("cut.txt");
    MazeEditorWidget editor;
    editor.setQuiet(true);
    editor.setText(kSmall);
    editor.cellClicked(2, 3);
    editor.cellClicked(3, 2);  // G is now walled off
    QVERIFY(!editor.isValid());
    QVERIFY2(editor.validationMessage().contains("reach"), qPrintable(editor.validationMessage()));
    QVERIFY(!editor.saveAs(path));
    QVERIFY(!QFile::exists(path));
    editor.undoStack()->undo();
    QVERIFY(editor.isValid());
    QVERIFY(editor.saveAs(path));
  }

  void badFileOpensWithLineAndColumn() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.txt");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("#####\n#S.G#\n#.X.#\n#####\n");
    file.close();
    MazeEditorWidget editor;
    editor.setQuiet(true);
    QVERIFY(editor.openFile(path));
    QVERIFY(!editor.isValid());
    QVERIFY2(editor.validationMessage().contains("bad.txt:3:3"), qPrintable(editor.validationMessage()));
    QVERIFY(!editor.openFile(dir.filePath("missing.txt")));
  }

  void sceneBodiesMapToCells() {
    MazeEditorWidget editor;
    editor.setText(kSmall);
    const auto& scene = editor.scene();
    QCOMPARE(scene.roles.size(), scene.description.bodies.size());
    QCOMPARE(scene.poses.poses.size(), scene.description.bodies.size());
    // 16 walls + 9 floor tiles + S + G.
    QCOMPARE(scene.roles.size(), std::size_t{27});
    int starts = 0;
    for (std::size_t i = 0; i < scene.roles.size(); ++i)
      if (scene.roles[i].kind == MazeBodyRole::Kind::Start) {
        ++starts;
        QCOMPARE(scene.roles[i].row, 1);
        QCOMPARE(scene.poses.poses[i].position.x(), 1.5f);
        QCOMPARE(scene.poses.poses[i].position.y(), 3.5f);
      }
    QCOMPARE(starts, 1);
  }

  void heatmapColoursTheFloorAndExports() {
    QTemporaryDir dir;
    MazeEditorWidget editor;
    editor.setQuiet(true);
    editor.setText(kSmall);
    QVERIFY(!editor.exportHeatmapCsv(dir.filePath("none.csv")));
    dojo::scenes::MazeValueMap map{5, 5, std::vector<double>(25, std::nan(""))};
    for (int r = 1; r < 4; ++r)
      for (int c = 1; c < 4; ++c)
        if (!(r == 2 && c == 2)) map.values[static_cast<std::size_t>(r * 5 + c)] = r + 0.1 * c;
    editor.setHeatmap(map);
    QCOMPARE(editor.scene().heatMin, 1.1);
    QCOMPARE(editor.scene().heatMax, 3.3);
    // The coldest and warmest tiles get the ends of the colour map.
    for (std::size_t i = 0; i < editor.scene().roles.size(); ++i) {
      const MazeBodyRole role = editor.scene().roles[i];
      if (role.kind != MazeBodyRole::Kind::Floor) continue;
      const Eigen::Vector4f colour = editor.scene().description.bodies[i].color;
      if (role.row == 1 && role.col == 1) QVERIFY(colour.isApprox(dojo::app::heatColour(0.0)));
      if (role.row == 3 && role.col == 3) QVERIFY(colour.isApprox(dojo::app::heatColour(1.0)));
    }
    const QString csvPath = dir.filePath("heat.csv");
    QVERIFY(editor.exportHeatmapCsv(csvPath));
    const QStringList lines = readText(csvPath).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 26);
    QCOMPARE(lines[0], QString("row,col,cell,value"));
    QCOMPARE(lines[1], QString("0,0,#,"));
    QCOMPARE(lines[7], QString("1,1,S,1.1"));
    // A run that is not a maze run (or no run at all) is refused with a message.
    QString error;
    QVERIFY(!editor.loadHeatmap(dir.filePath("no_such_run"), &error));
    QVERIFY(error.contains("no_such_run"));
  }

  void blankMazeIsValid() {
    QVERIFY(dojo::app::validateMazeText(MazeEditGrid::blank(4, 6).text(), "x").empty());
    MazeEditorWidget editor;
    editor.newMaze(12, 9);
    QVERIFY(editor.isValid());
    QCOMPARE(editor.text().split('\n', Qt::SkipEmptyParts).size(), 12);
  }
};

QTEST_MAIN(StudioMazeEditorTest)
#include "studio_maze_editor_test.moc"
