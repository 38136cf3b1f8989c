// The scene editor without OpenGL: palette, inspector and drag edits through the undo stack, save
// and reload, a bad file's error naming its line, autosave and recovery, Simulate keep/reset.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QListWidget>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "core/sim/scene_file.h"
#include "core/sim/scene_file_writer.h"
#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/editor/scene_inspector_widget.h"
#include "widgets/editor/scene_render.h"
#include "widgets/editor/scene_simulate_controller.h"
#include "widgets/editor/scene_tree_widget.h"
#include "widgets/params/param_editor.h"
#include "widgets/params/param_field_controller.h"
#include "widgets/params/param_panel.h"
#include "widgets/viewport/viewport_widget.h"

using dojo::widgets::PaletteKind;
using dojo::widgets::SceneDocument;
using dojo::widgets::SceneEditorWidget;
using dojo::widgets::SceneInspectorWidget;
using dojo::widgets::SceneItem;
using Vec3 = std::array<double, 3>;

namespace {

// A copy of the default scene in `dir`.
QString copyDefaultScene(const QTemporaryDir& dir) {
  const QString path = dir.filePath("bimanual_reach.yaml");
  QFile::copy(QStringLiteral(DOJO_TESTDATA_DIR "/../../resources/scenes/bimanual_reach.yaml"), path);
  QFile(path).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
  return path;
}

// What the user does in an inspector field: enter a valid value.
void enterValue(SceneEditorWidget& editor, const QString& key, const dojo::core::ParamValue& value,
                const QString& section = SceneInspectorWidget::kBodySection) {
  dojo::widgets::ParamFieldController* field = editor.inspector()->panel()->field(section, key);
  QVERIFY2(field, qPrintable("no inspector field " + key));
  emit field->editor()->valueEntered(value);
}

Eigen::Vector3f bodyPosition(const SceneDocument& doc, const std::string& name) {
  const int b = doc.scene().findBody(name);
  return b < 0 ? Eigen::Vector3f::Constant(-99.0f) : doc.scene().bodies[static_cast<std::size_t>(b)].pose.position;
}

}  // namespace

class SceneEditorDocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void addMoveUndoRedoSaveReload() {
    QTemporaryDir dir;
    const QString path = copyDefaultScene(dir);
    SceneEditorWidget editor;
    editor.document()->setAutosaveDir(dir.filePath("autosave"));
    QString error;
    QVERIFY2(editor.openFile(path, &error), qPrintable(error));
    QCOMPARE(editor.document()->scene().bodies.size(), std::size_t(2));
    QSignalSpy titles(&editor, &SceneEditorWidget::titleChanged);

    // Add a box from the palette: it is selected, shown in the inspector, and the title gets a star.
    editor.paletteAction(PaletteKind::Box)->trigger();
    SceneDocument& doc = *editor.document();
    QCOMPARE(doc.scene().bodies.size(), std::size_t(3));
    QCOMPARE(doc.scene().bodies.back().name, std::string("box"));
    QCOMPARE(doc.selection(), (SceneItem{SceneItem::Kind::Body, 2}));
    QCOMPARE(editor.inspector()->shownItem(), doc.selection());
    QVERIFY(doc.isDirty());
    QVERIFY(!titles.isEmpty());
    QCOMPARE(titles.last().at(0).toString(), QString("bimanual_reach.yaml*"));
    QCOMPARE(editor.title(), QString("bimanual_reach.yaml*"));
    const Eigen::Vector3f added = bodyPosition(doc, "box");

    // Numeric entry in the inspector; two edits of the same field merge into one undo step.
    enterValue(editor, "position", Vec3{0.5, 0.2, 0.9});
    enterValue(editor, "position", Vec3{0.3, 0.25, 0.80});
    QVERIFY(bodyPosition(doc, "box").isApprox(Eigen::Vector3f(0.3f, 0.25f, 0.8f)));
    QCOMPARE(doc.undoStack()->count(), 2);

    // A drag in the view (the offscreen platform has no GL: emit what the viewport emits on release).
    const int target = editor.render().targetOf(doc.selection());
    QVERIFY(target >= 0);
    dojo::core::Pose before = doc.scene().bodies[2].pose, after = before;
    after.position = {0.25f, 0.30f, 0.80f};
    after.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()));
    emit editor.viewport()->editTargetDragFinished(target, before, after);
    QVERIFY(bodyPosition(doc, "box").isApprox(after.position));
    // The inspector follows: its position field shows the dragged position.
    const auto* posField = editor.inspector()->panel()->field(SceneInspectorWidget::kBodySection, "position");
    QVERIFY(std::abs(std::get<Vec3>(posField->value())[1] - 0.30) < 1e-6);

    // Undo twice (drag, then the numeric edit), redo once (the numeric edit).
    doc.undoStack()->undo();
    QVERIFY(bodyPosition(doc, "box").isApprox(Eigen::Vector3f(0.3f, 0.25f, 0.8f)));
    doc.undoStack()->undo();
    QVERIFY(bodyPosition(doc, "box").isApprox(added));
    doc.undoStack()->redo();
    QVERIFY(bodyPosition(doc, "box").isApprox(Eigen::Vector3f(0.3f, 0.25f, 0.8f)));

    // Save, reload from disk, compare with the description in memory.
    QVERIFY2(doc.save(&error), qPrintable(error));
    QVERIFY(!doc.isDirty());
    QCOMPARE(titles.last().at(0).toString(), QString("bimanual_reach.yaml"));
    const dojo::sim::SceneDescription loaded = dojo::sim::loadSceneFile(path.toStdString());
    QCOMPARE(loaded.bodies.size(), doc.scene().bodies.size());
    QCOMPARE(loaded.robots.size(), doc.scene().robots.size());
    QCOMPARE(loaded.markers.size(), doc.scene().markers.size());
    QCOMPARE(dojo::sim::sceneToYaml(loaded), dojo::sim::sceneToYaml(doc.scene()));
    QVERIFY(loaded.bodies[2].pose.position.isApprox(Eigen::Vector3f(0.3f, 0.25f, 0.8f)));
    QCOMPARE(loaded.bodies[2].shape.kind, dojo::sim::ShapeKind::Box);
    // Kept as an artifact: the edited scene that `robodojo train --scene-file` is checked with.
    QVERIFY(QDir().mkpath(DOJO_ARTIFACT_DIR));
    const QString artifact = QDir(DOJO_ARTIFACT_DIR).filePath("scene_editor_edited.yaml");
    QFile::remove(artifact);
    QVERIFY(QFile::copy(path, artifact));
  }

  void badFileNamesTheLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.yaml");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(
        "gravity: [0, 0, -9.81]\n"
        "bodies:\n"
        "  - name: floor\n"
        "    shape: box\n"
        "    size: [1, 1, -0.1]\n"
        "    static: true\n");
    file.close();
    SceneEditorWidget editor;
    QString error;
    QVERIFY(!editor.openFile(path, &error));
    QVERIFY2(error.contains("bad.yaml:5"), qPrintable(error));
    QVERIFY2(error.contains("size"), qPrintable(error));
    QVERIFY(editor.currentFile().isEmpty());
  }

  void inspectorRefusesInconsistentEdits() {
    SceneEditorWidget editor;
    editor.document()->setAutosaveDir(QDir::tempPath() + "/scene_editor_test_autosave_unused");
    QVERIFY(editor.addItem(PaletteKind::Sphere));
    QSignalSpy refused(editor.inspector(), &SceneInspectorWidget::editRefused);
    // A dynamic plane is refused and the field shows the old value again.
    enterValue(editor, "shape", std::string("plane"));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(editor.document()->scene().bodies[0].shape.kind, dojo::sim::ShapeKind::Sphere);
    QCOMPARE(
        std::get<std::string>(editor.inspector()->panel()->params(SceneInspectorWidget::kBodySection)->value("shape")),
        std::string("sphere"));
    // A name another item has is refused.
    QVERIFY(editor.addItem(PaletteKind::Box));
    enterValue(editor, "name", std::string("sphere"));
    QCOMPARE(refused.count(), 2);
    QCOMPARE(editor.document()->scene().bodies[1].name, std::string("box"));
    editor.document()->discardAutosave();
  }

  void duplicateDeleteRename() {
    SceneEditorWidget editor;
    SceneDocument& doc = *editor.document();
    QVERIFY(editor.addItem(PaletteKind::Box));
    editor.action("duplicate")->trigger();
    QCOMPARE(doc.scene().bodies.size(), std::size_t(2));
    QCOMPARE(doc.scene().bodies[1].name, std::string("box_2"));
    doc.push(new dojo::widgets::RenameItemCommand(&doc, {SceneItem::Kind::Body, 1}, "crate"));
    QCOMPARE(doc.scene().bodies[1].name, std::string("crate"));
    QCOMPARE(editor.tree()->itemFor({SceneItem::Kind::Body, 1})->text(0), QString("crate"));
    editor.action("delete")->trigger();
    QCOMPARE(doc.scene().bodies.size(), std::size_t(1));
    doc.undoStack()->undo();
    QCOMPARE(doc.scene().bodies[1].name, std::string("crate"));
    doc.discardAutosave();
  }

  void autosaveIsWrittenAndRecovered() {
    QTemporaryDir dir;
    const QString path = copyDefaultScene(dir);
    const QString autosaveDir = dir.filePath("autosave");
    dojo::sim::SceneDescription edited;
    {
      SceneDocument doc;
      doc.setAutosaveDir(autosaveDir);
      doc.setAutosaveDelay(10);
      QVERIFY(doc.load(path));
      QVERIFY(!SceneDocument::findAutosave(autosaveDir));
      doc.push(new dojo::widgets::AddItemCommand(&doc, PaletteKind::Cylinder, Eigen::Vector3f(0.4f, 0.3f, 0.0f)));
      QTRY_VERIFY(QFile::exists(doc.autosavePath()));
      edited = doc.scene();
      // The document is destroyed without saving: a crash leaves exactly this behind.
    }
    const auto found = SceneDocument::findAutosave(autosaveDir);
    QVERIFY(found.has_value());
    QCOMPARE(found->originalFile, path);

    SceneDocument recovered;
    recovered.setAutosaveDir(autosaveDir);
    QString error;
    QVERIFY2(recovered.recoverAutosave(*found, &error), qPrintable(error));
    QCOMPARE(recovered.filePath(), path);
    QVERIFY(recovered.isDirty());
    QCOMPARE(dojo::sim::sceneToYaml(recovered.scene()), dojo::sim::sceneToYaml(edited));
    // Saving removes the copy.
    QVERIFY(recovered.save(&error));
    QVERIFY(!SceneDocument::findAutosave(autosaveDir));
  }

  void simulateKeepIsOneUndoableEdit() {
    SceneEditorWidget editor;
    SceneDocument& doc = *editor.document();
    QVERIFY(editor.addItem(PaletteKind::Box));
    // Lift the box 0.5 m: Simulate drops it (no floor: it falls freely).
    doc.push(new dojo::widgets::SetPropertyCommand(&doc, {SceneItem::Kind::Body, 0}, "position", Vec3{0, 0, 0.5}));
    const int edits = doc.undoStack()->count();
    editor.simulation()->setDuration(0.5);
    editor.action("simulate")->trigger();
    QVERIFY(editor.simulation()->isActive());
    editor.simulation()->finishNow();
    QVERIFY(editor.simulation()->isFinished());
    QVERIFY(!editor.paletteAction(PaletteKind::Box)->isEnabled());
    editor.simulation()->keep();
    QCOMPARE(doc.undoStack()->count(), edits + 1);
    QVERIFY(bodyPosition(doc, "box").z() < 0.0f);
    doc.undoStack()->undo();
    QVERIFY(bodyPosition(doc, "box").isApprox(Eigen::Vector3f(0, 0, 0.5f)));
    // Reset leaves the scene untouched.
    editor.action("simulate")->trigger();
    editor.simulation()->finishNow();
    editor.simulation()->reset();
    QCOMPARE(doc.undoStack()->count(), edits + 1);
    QVERIFY(bodyPosition(doc, "box").isApprox(Eigen::Vector3f(0, 0, 0.5f)));
    doc.discardAutosave();
  }

  void robotAndMarkerEdits() {
    QTemporaryDir dir;
    SceneEditorWidget editor;
    editor.document()->setAutosaveDir(dir.filePath("autosave"));
    QVERIFY(editor.openFile(copyDefaultScene(dir)));
    SceneDocument& doc = *editor.document();
    // A builder parameter of the robot, through its own inspector section.
    doc.setSelection({SceneItem::Kind::Robot, 0});
    enterValue(editor, "forearm_length", 0.16, SceneInspectorWidget::kRobotParamsSection);
    QCOMPARE(doc.scene().robots[0].params.number("forearm_length"), 0.16);
    doc.undoStack()->undo();
    QCOMPARE(doc.scene().robots[0].params.number("forearm_length"), 0.14);
    // One palette entry per robot builder; the new robot gets a unique name.
    QAction* robot = editor.paletteAction(PaletteKind::Robot, "humanoid_upper_body");
    QVERIFY(robot);
    robot->trigger();
    QCOMPARE(doc.scene().robots.size(), std::size_t(2));
    QVERIFY(doc.scene().robots[1].name != doc.scene().robots[0].name);
    // A spawn area turned into a point loses its size.
    editor.paletteAction(PaletteKind::SpawnArea)->trigger();
    const SceneItem area = doc.selection();
    QCOMPARE(area.kind, SceneItem::Kind::Marker);
    QCOMPARE(doc.scene().markers.back().kind, dojo::sim::SceneMarker::Kind::Area);
    enterValue(editor, "kind", std::string("point"), SceneInspectorWidget::kMarkerSection);
    QCOMPARE(doc.scene().markers.back().kind, dojo::sim::SceneMarker::Kind::Point);
    QVERIFY(doc.scene().markers.back().size.isZero());
    doc.undoStack()->undo();
    QCOMPARE(doc.scene().markers.back().kind, dojo::sim::SceneMarker::Kind::Area);
    // The scene still saves and parses back.
    QString error;
    QVERIFY2(doc.saveAs(dir.filePath("more.yaml"), &error), qPrintable(error));
    QCOMPARE(dojo::sim::loadSceneFile(dir.filePath("more.yaml").toStdString()).robots.size(), std::size_t(2));
  }

  void warningsAreListedAndSelect() {
    QTemporaryDir dir;
    SceneEditorWidget editor;
    editor.document()->setAutosaveDir(dir.filePath("autosave"));
    QVERIFY(editor.openFile(copyDefaultScene(dir)));
    SceneDocument& doc = *editor.document();
    QVERIFY(editor.warnings().empty());
    // A sphere pushed into the box on the table: one overlap warning, listed, marked in the tree.
    // The palette puts the sphere beside the box, on the table, not into it.
    QVERIFY(editor.addItem(PaletteKind::Sphere));
    QVERIFY(editor.warnings().empty());
    const Eigen::Vector3f placed = doc.scene().bodies.back().pose.position;
    qInfo("sphere placed at %.3f %.3f %.3f", placed.x(), placed.y(), placed.z());
    QVERIFY(std::abs(placed.z() - 0.77f) < 1e-5f);
    doc.push(new dojo::widgets::SetPropertyCommand(&doc, doc.selection(), "position", Vec3{0.22, 0.1, 0.77}));
    QCOMPARE(editor.warnings().size(), std::size_t(1));
    QCOMPARE(editor.warningsList()->count(), 1);
    QVERIFY(editor.warningsList()->item(0)->text().contains("overlap"));
    const SceneItem object{SceneItem::Kind::Body, doc.scene().findBody("object")};
    QVERIFY(!editor.tree()->itemFor(object)->icon(0).isNull());
    QVERIFY(editor.tree()->itemFor({SceneItem::Kind::Body, 0})->icon(0).isNull());
    // Clicking the warning selects the first body it names.
    doc.setSelection({});
    editor.warningsList()->setCurrentRow(0);
    QVERIFY(doc.selection().valid());
    QVERIFY(editor.warnings()[0].names.front() == sceneItemName(doc.scene(), doc.selection()));
    // Undoing both edits clears it.
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QVERIFY(editor.warnings().empty());
    QCOMPARE(editor.warningsList()->item(0)->text(), QString("No warnings."));
  }

  void readOnlyLocksEdits() {
    SceneEditorWidget editor;
    editor.setReadOnly(true);
    QVERIFY(!editor.addItem(PaletteKind::Box));
    QVERIFY(!editor.paletteAction(PaletteKind::Box)->isEnabled());
    QVERIFY(!editor.viewport()->editMode());
    editor.setReadOnly(false);
    QVERIFY(editor.addItem(PaletteKind::Box));
    editor.document()->discardAutosave();
  }

  void camerasAreDrawnAsFrustaOnTheirMounts() {
    // A camera on a body and one fixed in the world: each drawn as a translucent frustum at its pose,
    // neither an edit target; a camera whose mount is gone is not drawn.
    const dojo::sim::SceneDescription scene = dojo::sim::parseSceneText(R"(bodies:
  - {name: gripper, shape: box, size: [0.05, 0.05, 0.05], mass: 1, position: [0.1, 0.2, 0.3]}
cameras:
  - {name: wrist, mount: gripper, position: [0, 0, -0.05], rotation: [0, 1, 0, 0]}
  - {name: overview, position: [1, 0, 1]}
)",
                                                                        "cams.yaml");
    const dojo::widgets::SceneRender render = dojo::widgets::renderScene(scene);
    QCOMPARE(render.description.bodies.size(), std::size_t{3});
    QCOMPARE(render.targets.size(), std::size_t{1});
    const dojo::core::BodyVisual& wrist = render.description.bodies[1];
    QCOMPARE(wrist.name, std::string("wrist"));
    QVERIFY(wrist.shape == dojo::core::BodyVisual::Shape::Mesh);
    QCOMPARE(wrist.meshTriangles.cols(), Eigen::Index{6});
    QVERIFY((render.poses.poses[1].position - Eigen::Vector3f(0.1f, 0.2f, 0.25f)).norm() < 1e-6f);
    QVERIFY((render.poses.poses[2].position - Eigen::Vector3f(1.0f, 0.0f, 1.0f)).norm() < 1e-6f);
    dojo::sim::SceneDescription renamed = scene;
    renamed.bodies[0].name = "hand";
    QCOMPARE(dojo::widgets::renderScene(renamed).description.bodies.size(), std::size_t{2});
    // Renaming the mount in the editor carries the camera along.
    dojo::sim::SceneDescription edited = scene;
    dojo::widgets::renameSceneItem(edited, {SceneItem::Kind::Body, 0}, "hand");
    QCOMPARE(edited.cameras[0].config.mount, std::string("hand"));
    QCOMPARE(dojo::widgets::renderScene(edited).description.bodies.size(), std::size_t{3});
  }
};

QTEST_MAIN(SceneEditorDocumentTest)
#include "scene_editor_document_test.moc"
