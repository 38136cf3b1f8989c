// The object preview under Xvfb: a compound body of a scene file (drawn as the scene editor draws
// it) and a plain list of visuals are framed from their bounds, drawn (the grabbed view is not
// blank) and described by size; bounds are checked by hand.
#include <QtTest>

#include <QDialog>
#include <QDir>

#include "core/sim/scene_file.h"
#include "screenshot_checks.h"
#include "widgets/editor/scene_render.h"
#include "widgets/viewport/object_preview_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace {

// An L-shaped compound of a box and a hull, as in the scene editor's compound test.
const char* kScene = R"(bodies:
  - {name: floor, shape: plane, size: [2, 2], static: true}
  - name: ell
    shape: compound
    mass: 0.2
    color: [0.8, 0.4, 0.2, 1]
    pieces:
      - {shape: box, size: [0.1, 0.04, 0.04]}
      - {shape: convex_mesh, position: [0.03, 0, 0.05], vertices: [[-0.02, -0.02, -0.03], [0.02, -0.02, -0.03], [-0.02, 0.02, -0.03], [0.02, 0.02, -0.03], [0, 0, 0.03]]}
)";

}  // namespace

class ObjectPreviewTest : public QObject {
  Q_OBJECT

 private slots:
  void boundsOfPrimitivesAndPoses() {
    // A 0.2 × 0.1 × 0.1 box at (1, 0, 0) and a sphere of radius 0.05 at the origin.
    std::vector<dojo::core::BodyVisual> visuals(2);
    visuals[0].shape = dojo::core::BodyVisual::Shape::Box;
    visuals[0].size = {0.2f, 0.1f, 0.1f};
    visuals[1].shape = dojo::core::BodyVisual::Shape::Sphere;
    visuals[1].size = {0.05f, 0.05f, 0.05f};
    std::vector<dojo::core::Pose> poses(2);
    poses[0].position = {1.0f, 0.0f, 0.0f};
    const dojo::widgets::PreviewBounds b = dojo::widgets::previewBounds(visuals, poses);
    // The box spans x ∈ [-0.05, 1.1], y, z ∈ [-0.05, 0.05]: centre (0.525, 0, 0).
    QVERIFY(std::abs(b.centre.x() - 0.525f) < 1e-6f);
    QVERIFY(std::abs(b.radius - 0.5f * std::sqrt(1.15f * 1.15f + 0.1f * 0.1f + 0.1f * 0.1f)) < 1e-6f);
  }

  void compoundBodyOfASceneFileIsDrawn() {
    // The body as the editor draws it: one mesh of its pieces.
    const dojo::sim::SceneDescription scene = dojo::sim::parseSceneText(kScene, "compound.yaml");
    const dojo::widgets::SceneRender render = dojo::widgets::renderScene(scene);
    std::vector<dojo::core::BodyVisual> ell;
    for (const auto& visual : render.description.bodies)
      if (visual.name == "ell") ell.push_back(visual);
    QCOMPARE(ell.size(), std::size_t{1});

    dojo::widgets::ObjectPreviewWidget preview;
    preview.resize(480, 400);
    preview.show();
    QVERIFY(QTest::qWaitForWindowExposed(&preview));
    preview.setObject(ell, "ell");
    QTRY_VERIFY(preview.viewport()->isRendererReady());
    // Framed on the bounds: x ∈ [-0.05, 0.05], y ∈ [-0.02, 0.02], z ∈ [-0.02, 0.08].
    QVERIFY(std::abs(preview.description().cameraTarget.z() - 0.03f) < 1e-3f);
    QVERIFY(preview.description().cameraDistance < 0.5f);
    QVERIFY2(preview.infoText().contains("0.100 × 0.040 × 0.100 m"), qPrintable(preview.infoText()));
    QTest::qWait(200);
    const QImage image = preview.viewport()->grabFramebuffer();
    QDir().mkpath(DOJO_ARTIFACT_DIR);
    image.save(QDir(DOJO_ARTIFACT_DIR).filePath("object_preview.png"));
    // The object fills a good part of the view (not just background).
    const QString check = dojo::widgets_test::checkNotBlank(image, image.rect(), 8, 0.05);
    QVERIFY2(check.isEmpty(), qPrintable(check));

    // The dialog form opens with the same content.
    QDialog* dialog = dojo::widgets::showObjectPreview(nullptr, ell, "ell");
    QVERIFY(dialog->isVisible());
    QVERIFY(dialog->windowTitle().contains("ell"));
    dialog->close();
  }
};

QTEST_MAIN(ObjectPreviewTest)
#include "object_preview_gl_test.moc"
