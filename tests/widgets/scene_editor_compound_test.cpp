// The scene editor on a compound body (issue 12): it is drawn as one mesh of its pieces, and moved,
// rotated, duplicated, deleted and saved as a whole; the saved file keeps every piece.
#include <QtTest>

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "core/sim/scene_file.h"
#include "core/sim/scene_file_writer.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/editor/scene_inspector_widget.h"
#include "widgets/params/param_editor.h"
#include "widgets/params/param_field_controller.h"
#include "widgets/params/param_panel.h"
#include "widgets/viewport/viewport_widget.h"

using dojo::widgets::SceneDocument;
using dojo::widgets::SceneEditorWidget;
using dojo::widgets::SceneInspectorWidget;
using dojo::widgets::SceneItem;
using Vec3 = std::array<double, 3>;

namespace {

// A floor and an L-shaped compound of a box and a hull.
const char* kScene = R"(bodies:
  - {name: floor, shape: plane, size: [2, 2], static: true}
  - name: ell
    shape: compound
    mass: 0.2
    position: [0.1, 0, 0.05]
    pieces:
      - {shape: box, size: [0.1, 0.04, 0.04]}
      - {shape: convex_mesh, position: [0.03, 0, 0.05], vertices: [[-0.02, -0.02, -0.03], [0.02, -0.02, -0.03], [-0.02, 0.02, -0.03], [0.02, 0.02, -0.03], [0, 0, 0.03]]}
)";

}  // namespace

class SceneEditorCompoundTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void compoundBodiesAreDrawnMovedAndSaved() {
    QTemporaryDir dir;
    const QString path = dir.filePath("compound.yaml");
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(kScene);
    }
    SceneEditorWidget editor;
    editor.document()->setAutosaveDir(dir.filePath("autosave"));
    QString error;
    QVERIFY2(editor.openFile(path, &error), qPrintable(error));
    SceneDocument& doc = *editor.document();
    const SceneItem ell{SceneItem::Kind::Body, 1};

    // Drawn as one mesh: the box's 12 triangles and the pyramid's 6.
    const dojo::core::BodyVisual& visual = editor.render().description.bodies[1];
    QCOMPARE(visual.shape, dojo::core::BodyVisual::Shape::Mesh);
    QCOMPARE(visual.meshTriangles.cols(), Eigen::Index(18));

    // Move it by a drag and turn it in the inspector.
    doc.setSelection(ell);
    const int target = editor.render().targetOf(ell);
    QVERIFY(target >= 0);
    dojo::core::Pose before = doc.scene().bodies[1].pose, after = before;
    after.position = {0.3f, 0.2f, 0.05f};
    emit editor.viewport()->editTargetDragFinished(target, before, after);
    dojo::widgets::ParamFieldController* rotation =
        editor.inspector()->panel()->field(SceneInspectorWidget::kBodySection, "rotation");
    QVERIFY(rotation);
    emit rotation->editor()->valueEntered(Vec3{0.0, 0.0, 90.0});
    QVERIFY(doc.scene().bodies[1].pose.position.isApprox(Eigen::Vector3f(0.3f, 0.2f, 0.05f)));
    QVERIFY(
        (doc.scene().bodies[1].pose.orientation * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitY(), 1e-5f));

    // Duplicate it, delete the original, save and read the file back: the pieces are intact.
    editor.action("duplicate")->trigger();
    QCOMPARE(doc.scene().bodies.size(), std::size_t(3));
    QCOMPARE(doc.scene().bodies[2].shape.pieces.size(), std::size_t(2));
    doc.setSelection(ell);
    editor.action("delete")->trigger();
    QCOMPARE(doc.scene().bodies.size(), std::size_t(2));
    QCOMPARE(doc.scene().bodies[1].name, std::string("ell_2"));
    QVERIFY2(doc.save(&error), qPrintable(error));
    const dojo::sim::SceneDescription loaded = dojo::sim::loadSceneFile(path.toStdString());
    QCOMPARE(loaded.bodies[1].shape.kind, dojo::sim::ShapeKind::Compound);
    QCOMPARE(loaded.bodies[1].shape.pieces.size(), std::size_t(2));
    QCOMPARE(loaded.bodies[1].shape.pieces[1].shape.vertices.cols(), Eigen::Index(5));
    QCOMPARE(dojo::sim::sceneToYaml(loaded), dojo::sim::sceneToYaml(doc.scene()));
    doc.discardAutosave();
  }
};

QTEST_MAIN(SceneEditorCompoundTest)
#include "scene_editor_compound_test.moc"
