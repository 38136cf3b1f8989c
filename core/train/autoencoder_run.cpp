// The autoencoder run folder: checks, then training with loss.csv rewritten after each epoch (so a
// watcher sees the curves grow), then the model and the summary, every file written atomically.
#include "core/train/autoencoder_run.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/train/csv_table.h"
#include "core/train/json_text.h"
#include "core/train/reconstruction_figure.h"

namespace dojo::core {
namespace {

constexpr const char* kLossHeader = "epoch,train_mse,validation_mse,seconds\n";

}  // namespace

AutoencoderRunSummary runAutoencoderTraining(const ImageDataset& dataset, const AutoencoderRunOptions& options) {
  // Everything that can be refused is refused before the folder is touched.
  const std::string where = options.folder.string();
  if (options.spec.height != dataset.height || options.spec.width != dataset.width ||
      options.spec.channels != dataset.channels)
    throw InputError({.key = "images"}, "the dataset's images do not match the autoencoder's input size");
  try {
    nn::validateAutoencoderSpec(options.spec);
  } catch (const std::invalid_argument& error) {
    throw InputError({.key = "height"}, error.what());
  }
  if (std::filesystem::exists(options.folder / kAutoencoderLossFile) ||
      std::filesystem::exists(options.folder / kAutoencoderModelFile))
    throw InputError({where, 0, 0, "--out"}, "already holds an autoencoder run; choose another folder");
  AutoencoderModel model = AutoencoderModel::create(options.spec, options.train.seed);
  model.inputScale = dataset.scale;
  validateAutoencoderTrainOptions(options.train);
  std::error_code error;
  std::filesystem::create_directories(options.folder, error);
  if (error) throw InputError({where, 0, 0, "--out"}, "cannot create the folder: " + error.message());

  // Training, with the loss table rewritten after each epoch.
  std::string table = kLossHeader;
  auto onEpoch = [&](const AutoencoderEpoch& e) {
    std::ostringstream row;
    row << e.epoch << ',' << formatNumber(e.trainMse) << ',' << formatNumber(e.validationMse) << ','
        << formatNumber(e.seconds) << '\n';
    table += row.str();
    writeFileAtomically(options.folder / kAutoencoderLossFile, table);
    if (options.onEpoch) options.onEpoch(e);
    return true;
  };
  AutoencoderRunSummary summary;
  summary.result = trainAutoencoder(model, dataset.train, options.train, onEpoch, options.onBatch);

  // The test-set MSE of the kept (best) weights, the timing, then the files.
  summary.testMse = dataset.test.cols() > 0 ? reconstructionMse(model, dataset.test) : 0.0;
  double seconds = 0.0;
  for (const auto& e : summary.result.epochs) seconds += e.seconds;
  summary.secondsPerEpoch = seconds / static_cast<double>(summary.result.epochs.size());
  summary.secondsPer1000Images = summary.secondsPerEpoch * 1000.0 / summary.result.trainImages;
  summary.encoderPath = options.folder / kAutoencoderModelFile;
  writeAutoencoderFile(summary.encoderPath, model);
  JsonObject json;
  json.string("data", options.dataSource)
      .string("source", dataset.source)
      .integer("train_images", summary.result.trainImages)
      .integer("validation_images", summary.result.validationImages)
      .integer("test_images", dataset.test.cols())
      .integer("epochs", static_cast<long long>(summary.result.epochs.size()))
      .integer("best_epoch", summary.result.bestEpoch)
      .boolean("stopped_early", summary.result.stoppedEarly)
      .number("best_validation_mse", summary.result.bestValidationMse)
      .number("test_mse", summary.testMse)
      .number("seconds_per_epoch", summary.secondsPerEpoch)
      .number("seconds_per_1000_images", summary.secondsPer1000Images)
      .integer("threads", options.train.threads)
      .integer("latent", options.spec.latent);
  writeFileAtomically(options.folder / kAutoencoderSummaryFile, json.str() + "\n");
  // The figure: the first test images beside their reconstructions.
  if (dataset.test.cols() > 0 && dataset.channels == 1) {
    const Eigen::MatrixXf shown = dataset.test.leftCols(std::min<Eigen::Index>(8, dataset.test.cols()));
    const Eigen::MatrixXf rebuilt = model.reconstruct(shown);
    writeFileAtomically(options.folder / kAutoencoderFigureFile,
                        reconstructionFigurePgm(shown, rebuilt, dataset.width, dataset.height));
  }
  return summary;
}

bool isAutoencoderRun(const std::filesystem::path& folder) {
  std::ifstream in(folder / kAutoencoderLossFile);
  std::string header;
  return in && std::getline(in, header) && header + "\n" == kLossHeader;
}

AutoencoderLossCurves readAutoencoderLoss(const std::filesystem::path& folder) {
  const CsvTable table = CsvTable::read(folder / kAutoencoderLossFile);
  if (!table.exists()) throw InputError({(folder / kAutoencoderLossFile).string()}, "no such file");
  AutoencoderLossCurves curves;
  auto column = [&](const char* name, std::vector<double>& out) {
    const auto values = table.numbers(name);
    if (!values) throw InputError({(folder / kAutoencoderLossFile).string(), 0, 0, name}, "not a numeric column");
    out = *values;
  };
  column("epoch", curves.epoch);
  column("train_mse", curves.trainMse);
  column("validation_mse", curves.validationMse);
  return curves;
}

}  // namespace dojo::core
