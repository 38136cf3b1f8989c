#pragma once
// AutoencoderPanel: an autoencoder run's loss curves above images beside their reconstructions.

#include <QString>
#include <QWidget>

#include <filesystem>
#include <memory>
#include <vector>

#include "core/base/camera_frame.h"
#include "core/train/autoencoder_file.h"

namespace dojo::widgets {

class CurvePlotWidget;
class ReconstructionView;

/// Opens an autoencoder run folder (`robodojo autoencoder train`): its loss.csv as "train MSE" and
/// "validation MSE" curves over epochs (log y), its encoder.ae as the model; then shows the first
/// images of a dataset (its test images, else its training images) or live camera frames beside
/// the model's reconstructions, each with its MSE.
class AutoencoderPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AutoencoderPanel(QWidget* parent = nullptr);
  ~AutoencoderPanel() override;

  /// Loads a run folder: its curves, its model and, when summary.json names a readable dataset, that
  /// dataset's images. Returns false with `error` set when it is no autoencoder run or a file is bad.
  bool openRun(const QString& folder, QString* error = nullptr);
  /// Reconstructs the first `count` images of a dataset file (or collect folder) with the open model.
  bool openDataset(const QString& path, int count = 8, QString* error = nullptr);
  /// Reconstructs the depth of live camera frames (scaled by the model's input scale); frames of
  /// another size than the model's are skipped.
  void showFrames(const std::vector<core::CameraFrame>& frames);

  CurvePlotWidget* lossPlot() const { return m_plot; }
  ReconstructionView* reconstructions() const { return m_view; }
  /// Whether a model is loaded.
  bool hasModel() const { return m_model != nullptr; }

 signals:
  /// A short status line (what is shown, the mean MSE).
  void status(const QString& text);

 private:
  void showImages(const Eigen::MatrixXf& images, const QString& label);

  CurvePlotWidget* m_plot = nullptr;
  ReconstructionView* m_view = nullptr;
  std::unique_ptr<core::AutoencoderModel> m_model;
};

}  // namespace dojo::widgets
