#pragma once
// An autoencoder run folder: training with loss.csv after every epoch, then encoder.ae and
// summary.json (test-set MSE, epoch time). The studio opens such folders for their loss curves.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/train/autoencoder_trainer.h"
#include "core/train/image_dataset.h"

namespace dojo::core {

/// File names inside an autoencoder run folder.
inline constexpr const char* kAutoencoderLossFile = "loss.csv";
inline constexpr const char* kAutoencoderModelFile = "encoder.ae";
inline constexpr const char* kAutoencoderSummaryFile = "summary.json";
/// The first (up to 8) test images beside their reconstructions, binary PGM.
inline constexpr const char* kAutoencoderFigureFile = "reconstructions.pgm";

/// What runAutoencoderTraining needs.
struct AutoencoderRunOptions {
  /// The run folder (created; one that already holds loss.csv or encoder.ae is refused).
  std::filesystem::path folder;
  AutoencoderTrainOptions train;
  /// The shape; its height, width and channels must match the dataset.
  nn::AutoencoderSpec spec;
  /// Where the dataset came from (recorded in summary.json).
  std::string dataSource;
  /// Progress, forwarded from the trainer.
  AutoencoderBatchCallback onBatch;
  std::function<void(const AutoencoderEpoch&)> onEpoch;
};

/// The outcome of a run.
struct AutoencoderRunSummary {
  AutoencoderTrainResult result;
  /// MSE of the best model on the dataset's test images (0 when it has none).
  double testMse = 0.0;
  /// Mean training time per epoch, and per 1000 training images.
  double secondsPerEpoch = 0.0;
  double secondsPer1000Images = 0.0;
  std::filesystem::path encoderPath;
};

/// Trains the spec's autoencoder on dataset.train (validation split inside it), rewriting loss.csv
/// atomically after every epoch (columns epoch, train_mse, validation_mse, seconds), then writes
/// encoder.ae, summary.json and (with test images) reconstructions.pgm atomically. Bad options or
/// folder throw InputError before anything is written.
AutoencoderRunSummary runAutoencoderTraining(const ImageDataset& dataset, const AutoencoderRunOptions& options);

/// Per-epoch losses of a run folder's loss.csv.
struct AutoencoderLossCurves {
  std::vector<double> epoch, trainMse, validationMse;
};

/// True when `folder` holds an autoencoder run (its loss.csv has the autoencoder's columns).
bool isAutoencoderRun(const std::filesystem::path& folder);

/// Reads `folder`/loss.csv; a missing or malformed file throws InputError naming it, line and column.
AutoencoderLossCurves readAutoencoderLoss(const std::filesystem::path& folder);

}  // namespace dojo::core
