// The scene editor at 1280 × 800 under Xvfb: a real mouse drag in the view moves a body through
// the undo stack; then a screenshot with a selected body and its inspector, saved as
// DOJO_ARTIFACT_DIR/scene_editor.png.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "screenshot_checks.h"
#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/editor/scene_inspector_widget.h"
#include "widgets/viewport/viewport_widget.h"

using dojo::widgets::SceneItem;

namespace {

// Sends a mouse event with the left button as a real drag would have it.
void sendMouse(QWidget* widget, QEvent::Type type, const QPointF& at, Qt::MouseButton button, Qt::MouseButtons held) {
  QMouseEvent event(type, at, widget->mapToGlobal(at), button, held, Qt::NoModifier);
  QCoreApplication::sendEvent(widget, &event);
}

}  // namespace

class SceneEditorScreenshotTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void dragThenScreenshot() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bimanual_reach.yaml");
    QVERIFY(QFile::copy(QStringLiteral(DOJO_TESTDATA_DIR "/../../resources/scenes/bimanual_reach.yaml"), path));
    QFile(path).setPermissions(QFile::ReadOwner | QFile::WriteOwner);

    dojo::widgets::SceneEditorWidget editor;
    editor.document()->setAutosaveDir(dir.filePath("autosave"));
    QString error;
    QVERIFY2(editor.openFile(path, &error), qPrintable(error));
    editor.resize(1280, 800);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    QTest::qWait(200);
    dojo::widgets::ViewportWidget* view = editor.viewport();
    QVERIFY(view->isRendererReady());

    // A click on the table top selects the table.
    dojo::widgets::SceneDocument& doc = *editor.document();
    dojo::widgets::OrbitCamera camera = view->camera();
    camera.setViewportSize(view->width(), view->height());
    const Eigen::Vector2f tablePixel = camera.project(Eigen::Vector3f(0.5f, -0.3f, 0.72f));
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(int(tablePixel.x()), int(tablePixel.y())));
    QCOMPARE(doc.selection(), (SceneItem{SceneItem::Kind::Body, doc.scene().findBody("table")}));

    // Select the box on the table and grab it near a corner of its top face (the middle holds the gizmo's arrows).
    const SceneItem object{SceneItem::Kind::Body, doc.scene().findBody("object")};
    doc.setSelection(object);
    const Eigen::Vector3f start = doc.scene().bodies[1].pose.position;
    const Eigen::Vector2f pixel = camera.project(start + Eigen::Vector3f(0.03f, 0.065f, 0.05f));
    const QPointF from(pixel.x(), pixel.y());
    QVERIFY(view->rect().contains(from.toPoint()));
    QCOMPARE(view->bodyAt(from.toPoint()), editor.render().targets[1].bodies.front());

    // A real drag: press, move in steps, release.
    sendMouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    for (int i = 1; i <= 10; ++i)
      sendMouse(view, QEvent::MouseMove, from + QPointF(-6.0 * i, 2.0 * i), Qt::NoButton, Qt::LeftButton);
    sendMouse(view, QEvent::MouseButtonRelease, from + QPointF(-60.0, 20.0), Qt::LeftButton, Qt::NoButton);
    QTest::qWait(50);
    const Eigen::Vector3f moved = doc.scene().bodies[1].pose.position;
    qInfo("box moved from (%.3f %.3f %.3f) to (%.3f %.3f %.3f)", start.x(), start.y(), start.z(), moved.x(), moved.y(),
          moved.z());
    QVERIFY2((moved - start).norm() > 0.01f, "the drag did not move the box");
    QVERIFY(doc.isDirty());
    QCOMPARE(doc.selection(), object);
    // Snapped to the 5 cm grid in x and y on the horizontal plane through the grab point.
    QVERIFY(std::abs(moved.x() / 0.05f - std::round(moved.x() / 0.05f)) < 1e-3f);
    QVERIFY(std::abs(moved.y() / 0.05f - std::round(moved.y() / 0.05f)) < 1e-3f);
    QVERIFY(std::abs(moved.z() - start.z()) < 1e-5f);

    // Undo restores it exactly.
    doc.undoStack()->undo();
    QVERIFY(doc.scene().bodies[1].pose.position.isApprox(start));
    QVERIFY(!doc.isDirty());

    // A sphere from the palette, placed into the box: an overlap warning in the list, the tree and the view.
    QVERIFY(editor.addItem(dojo::widgets::PaletteKind::Sphere));
    doc.push(new dojo::widgets::SetPropertyCommand(&doc, doc.selection(), "position",
                                                   std::array<double, 3>{0.22, 0.1, 0.77}));
    QCOMPARE(editor.warnings().size(), std::size_t(1));
    QCOMPARE(editor.warnings().front().kind, dojo::sim::SceneWarning::Kind::Overlap);

    // The screenshot: the box selected, its inspector open, the warning below.
    doc.setSelection(object);
    QCOMPARE(editor.inspector()->shownItem(), object);
    view->camera().setDistance(view->camera().distance() * 0.75f);
    view->update();
    QTest::qWait(300);
    const QImage image = editor.grab().toImage();
    QCOMPARE(image.size(), QSize(1280, 800) * editor.devicePixelRatio());
    QVERIFY(QDir().mkpath(DOJO_ARTIFACT_DIR));
    const QString saved =
        dojo::widgets_test::saveScreenshot(image, QDir(DOJO_ARTIFACT_DIR).filePath("scene_editor.png"));
    QVERIFY2(saved.isEmpty(), qPrintable(saved));
    // The editor's 3D view shows the scene with its gizmo, the inspector its form.
    const QString viewCheck =
        dojo::widgets_test::checkNotBlank(image, dojo::widgets_test::regionIn(image, view, &editor));
    QVERIFY2(viewCheck.isEmpty(), qPrintable("viewport: " + viewCheck));
  }
};

QTEST_MAIN(SceneEditorScreenshotTest)
#include "scene_editor_screenshot_gl_test.moc"
