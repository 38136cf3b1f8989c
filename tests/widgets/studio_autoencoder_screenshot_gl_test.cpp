// Under Xvfb: the studio's autoencoder window over a run folder (loss curves above test images
// beside their reconstructions), saved as DOJO_ARTIFACT_DIR/studio_autoencoder.png and checked for
// content; plus the panel's refusals (not a run, a corrupt model).
//
// The run is a tiny one trained here on synthetic 32 × 32 images (bright squares), or
// DOJO_SCREENSHOT_AUTOENCODER_RUN, a folder from `robodojo autoencoder train`.

#include <QtTest>

#include <QTemporaryDir>

#include "app/studio/autoencoder_window.h"
#include "core/base/atomic_file.h"
#include "core/base/rng.h"
#include "core/train/autoencoder_run.h"
#include "screenshot_checks.h"
#include "widgets/autoencoder/autoencoder_panel.h"
#include "widgets/autoencoder/reconstruction_view.h"
#include "widgets/study/curve_plot_widget.h"

namespace {

// 32 × 32 images of a bright square on a dark floor.
Eigen::MatrixXf squares(int count, std::uint64_t seed) {
  dojo::core::Rng rng(seed);
  Eigen::MatrixXf images = Eigen::MatrixXf::Constant(1024, count, 0.1f);
  for (int i = 0; i < count; ++i) {
    const int x0 = static_cast<int>(rng.integer(22)), y0 = static_cast<int>(rng.integer(22));
    for (int y = y0; y < y0 + 10; ++y)
      for (int x = x0; x < x0 + 10; ++x) images(y * 32 + x, i) = 0.9f;
  }
  return images;
}

// A finished run folder with its dataset beside it (named in summary.json).
void trainTinyRun(const QString& dir) {
  dojo::core::ImageDataset dataset;
  dataset.height = dataset.width = 32;
  dataset.train = squares(200, 1);
  dataset.test = squares(8, 2);
  const std::string data = (dir + "/images.dataset").toStdString();
  dojo::core::writeImageDataset(data, dataset);
  dojo::core::AutoencoderRunOptions options;
  options.folder = (dir + "/run").toStdString();
  options.spec = {.height = 32, .width = 32, .channels = 1, .filters = 8, .latent = 16};
  options.train = {.epochs = 12, .batchSize = 16, .learningRate = 2e-3, .patience = 0};
  options.dataSource = data;
  dojo::core::runAutoencoderTraining(dataset, options);
}

}  // namespace

class StudioAutoencoderScreenshotGlTest : public QObject {
  Q_OBJECT

 private slots:
  void autoencoderWindowScreenshot() {
    QTemporaryDir scratch;
    QString run = qEnvironmentVariable("DOJO_SCREENSHOT_AUTOENCODER_RUN");
    if (run.isEmpty()) {
      trainTinyRun(scratch.path());
      run = scratch.filePath("run");
    }
    dojo::app::AutoencoderWindow window;
    window.resize(960, 820);
    QVERIFY(window.openRun(run));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // Two curves with one point per epoch, and reconstructions of the dataset's test images.
    const auto& curves = window.panel()->lossPlot()->curves();
    QCOMPARE(static_cast<int>(curves.size()), 2);
    QVERIFY(curves[0].x.size() >= 2);
    QCOMPARE(curves[1].y.size(), curves[0].x.size());
    QVERIFY(window.panel()->hasModel());
    const auto& pairs = window.panel()->reconstructions()->pairs();
    QVERIFY(!pairs.empty());
    QCOMPARE(pairs[0].output.size(), pairs[0].input.size());
    QTest::qWait(200);
    const QImage shot = window.grab().toImage();
    QDir().mkpath(DOJO_ARTIFACT_DIR);
    QVERIFY(shot.save(QString(DOJO_ARTIFACT_DIR) + "/studio_autoencoder.png"));
    // The image area shows grey images (not a blank panel); the plot shows its curves.
    const QRect images = dojo::widgets_test::regionIn(shot, window.panel()->reconstructions(), &window);
    const QString shown = dojo::widgets_test::checkNotBlank(shot, images, 8, 0.05);
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
  }

  void refusesWhatIsNoAutoencoderRun() {
    QTemporaryDir scratch;
    dojo::widgets::AutoencoderPanel panel;
    QString error;
    QVERIFY(!panel.openRun(scratch.path(), &error));
    QVERIFY2(error.contains("not an autoencoder run"), qPrintable(error));
    // A run whose model file is corrupt: the error names the file.
    dojo::core::writeFileAtomically((scratch.path() + "/loss.csv").toStdString(),
                                    "epoch,train_mse,validation_mse,seconds\n1,0.5,0.4,1\n");
    dojo::core::writeFileAtomically((scratch.path() + "/encoder.ae").toStdString(), "DOJOAENC garbage");
    QVERIFY(!panel.openRun(scratch.path(), &error));
    QVERIFY2(error.contains("encoder.ae"), qPrintable(error));
    QVERIFY(!panel.hasModel());
  }
};

QTEST_MAIN(StudioAutoencoderScreenshotGlTest)
#include "studio_autoencoder_screenshot_gl_test.moc"
