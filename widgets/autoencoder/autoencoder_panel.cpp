// The panel: a vertical splitter, curves on top, reconstructions below. Files are read with the
// core readers (readAutoencoderLoss, readAutoencoderFile, readImageDataset), so the studio refuses
// exactly what the CLI refuses, with the same messages.
#include "widgets/autoencoder/autoencoder_panel.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSplitter>
#include <QVBoxLayout>

#include "core/base/input_error.h"
#include "core/train/autoencoder_run.h"
#include "core/train/image_dataset.h"
#include "widgets/autoencoder/reconstruction_view.h"
#include "widgets/study/curve_plot_widget.h"

namespace dojo::widgets {

AutoencoderPanel::AutoencoderPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  m_plot = new CurvePlotWidget(splitter);
  m_plot->setAxisLabels(tr("epoch"), tr("MSE"));
  m_plot->setLogY(true);
  m_plot->setPlaceholder(tr("Open an autoencoder run folder to see its loss curves."));
  m_view = new ReconstructionView(splitter);
  splitter->addWidget(m_plot);
  splitter->addWidget(m_view);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  layout->addWidget(splitter);
}

AutoencoderPanel::~AutoencoderPanel() = default;

bool AutoencoderPanel::openRun(const QString& folder, QString* error) {
  const std::filesystem::path dir = folder.toStdString();
  try {
    if (!core::isAutoencoderRun(dir))
      throw core::InputError({folder.toStdString()}, "not an autoencoder run folder (no loss.csv of one)");
    // The curves.
    const core::AutoencoderLossCurves curves = core::readAutoencoderLoss(dir);
    m_plot->setCurves({{tr("train MSE"), curves.epoch, curves.trainMse, {}, {}},
                       {tr("validation MSE"), curves.epoch, curves.validationMse, {}, {}}});
    // The model, when training has finished.
    m_model.reset();
    m_view->setPairs({});
    const std::filesystem::path model = dir / core::kAutoencoderModelFile;
    if (!std::filesystem::exists(model)) {
      emit status(tr("%1 epochs so far; no encoder.ae yet").arg(curves.epoch.size()));
      return true;
    }
    m_model = std::make_unique<core::AutoencoderModel>(core::readAutoencoderFile(model));
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  // The dataset summary.json names, when it is still there.
  QFile summary(QDir(folder).filePath(core::kAutoencoderSummaryFile));
  if (summary.open(QIODevice::ReadOnly)) {
    const QString data = QJsonDocument::fromJson(summary.readAll()).object().value("data").toString();
    if (!data.isEmpty() && QFile::exists(data)) return openDataset(data, 8, error);
  }
  emit status(tr("model loaded; open a dataset to see reconstructions"));
  return true;
}

bool AutoencoderPanel::openDataset(const QString& path, int count, QString* error) {
  if (!m_model) {
    if (error) *error = tr("open an autoencoder run first");
    return false;
  }
  try {
    std::filesystem::path file = path.toStdString();
    if (std::filesystem::is_directory(file)) file /= "images.dataset";
    const core::ImageDataset dataset = core::readImageDataset(file);
    if (dataset.imageSize() != m_model->spec.imageSize())
      throw core::InputError({file.string(), 0, 0, "height"}, "images are not of the model's size");
    const bool test = dataset.test.cols() > 0;
    const Eigen::MatrixXf& source = test ? dataset.test : dataset.train;
    showImages(source.leftCols(std::min<Eigen::Index>(count, source.cols())), test ? tr("test") : tr("train"));
  } catch (const core::InputError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void AutoencoderPanel::showFrames(const std::vector<core::CameraFrame>& frames) {
  if (!m_model) return;
  // Depth planes of the model's size, scaled as the training images were.
  std::vector<const core::CameraFrame*> usable;
  for (const auto& frame : frames)
    if (frame.width == m_model->spec.width && frame.height == m_model->spec.height &&
        static_cast<int>(frame.depth.size()) == frame.width * frame.height)
      usable.push_back(&frame);
  Eigen::MatrixXf images(m_model->spec.imageSize(), static_cast<Eigen::Index>(usable.size()));
  for (std::size_t i = 0; i < usable.size(); ++i)
    images.col(static_cast<Eigen::Index>(i)) =
        Eigen::Map<const Eigen::VectorXf>(usable[i]->depth.data(), images.rows()) * m_model->inputScale;
  showImages(images, tr("live"));
}

void AutoencoderPanel::showImages(const Eigen::MatrixXf& images, const QString& label) {
  // One forward pass for all of them, then one pair per image with its own MSE.
  std::vector<ImagePair> pairs;
  if (images.cols() == 0) {
    m_view->setPairs({});
    return;
  }
  const nn::Matrix output = m_model->reconstruct(images);
  double total = 0.0;
  for (Eigen::Index i = 0; i < images.cols(); ++i) {
    const double mse = (output.col(i) - images.col(i)).squaredNorm() / static_cast<double>(images.rows());
    total += mse;
    pairs.push_back({m_model->spec.width, m_model->spec.height, images.col(i), output.col(i),
                     tr("%1 %2, MSE %3").arg(label).arg(i + 1).arg(mse, 0, 'g', 3)});
  }
  m_view->setPairs(std::move(pairs));
  emit status(tr("%1 %2 images, mean MSE %3").arg(images.cols()).arg(label).arg(total / images.cols(), 0, 'g', 3));
}

}  // namespace dojo::widgets
