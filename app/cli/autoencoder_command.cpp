// robodojo autoencoder collect --scene S [--set k=v]... [--test-set k=v]... --images N --test-images M --out DIR
// robodojo autoencoder train DATA --out RUN [--epochs N] [--batch N] [--learning-rate X] [--patience N] ...
//
// collect: a random agent's images (camera depth or image observation) into DIR/images.dataset.
// train: the spec's autoencoder on a dataset, with loss.csv, encoder.ae and the test-set MSE in RUN.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/app_catalog.h"
#include "app/cli/cli_support.h"
#include "app/cli/command.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/env/env_factory.h"
#include "core/train/autoencoder_run.h"
#include "core/train/image_collection.h"
#include "core/train/run_config.h"

namespace dojo::app {
namespace {

// The dataset file inside a collect folder.
constexpr const char* kDatasetName = "images.dataset";

// A redrawn progress line on a terminal; every `lineEvery`-th update as a plain line otherwise.
class ProgressLine {
 public:
  explicit ProgressLine(bool terminal) : m_terminal(terminal) {}
  void show(const std::string& text, double fraction) {
    if (!m_terminal) return;
    const int width = 30, filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
    std::cout << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << text << "\033[K" << std::flush;
    m_shown = true;
  }
  void line(const std::string& text) {
    if (m_shown) std::cout << "\r\033[K";
    m_shown = false;
    std::cout << text << std::endl;
  }

 private:
  bool m_terminal;
  bool m_shown = false;
};

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::setprecision(digits) << value;
  return out.str();
}

class AutoencoderCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub = parent.add_subcommand("autoencoder", "Collect depth images and train the depth autoencoder.");
    sub->require_subcommand(1);
    declareCollect(*sub);
    declareTrain(*sub);
    return sub;
  }

  int run() override { return m_collect->parsed() ? runCollect() : runTrain(); }

 private:
  void declareCollect(CLI::App& parent) {
    m_collect = parent.add_subcommand("collect", "Images a uniformly random agent sees, into DIR/images.dataset.");
    m_collect->add_option("--scene", m_scene, "Scene id (cameras or an image observation).")->required();
    m_collect->add_option("--set", m_sets, "Scene parameter for all images: key=value.")->take_all();
    m_collect->add_option("--test-set", m_testSets, "Scene parameter for the test images only (test objects).")
        ->take_all();
    m_collect->add_option("--images", m_images, "Training images.")->default_val(18000)->check(CLI::Range(1, 10000000));
    m_collect->add_option("--test-images", m_testImages, "Test images.")
        ->default_val(2000)
        ->check(CLI::Range(0, 10000000));
    m_collect->add_option("--seed", m_seed, "Seed of the random agent.")->default_val(1);
    m_collect->add_option("--camera", m_camera, "Camera whose depth is taken (default: the first).");
    m_collect->add_option("--channel", m_channel, "Channel of an image observation.")->default_val(0);
    m_collect->add_option("--scale", m_scale, "Factor every image is multiplied by (1/255 for 8-bit frames).")
        ->default_val(1.0);
    m_collect->add_option("--blank", m_blank, "Drawables set to depth 0 (floor, gripper, table, tray).")
        ->delimiter(',');
    m_collect->add_option("--every", m_every, "Keep one image every this many steps.")->default_val(1);
    m_collect->add_option("--out", m_out, "Folder to write images.dataset into.")->required();
  }

  void declareTrain(CLI::App& parent) {
    m_train = parent.add_subcommand("train", "Train the autoencoder (MSE, Adam, early stopping) into a run folder.");
    m_train->add_option("data", m_data, "A dataset file or a collect folder.")->required();
    m_train->add_option("--out", m_out, "Run folder (created; must not hold an autoencoder run).")->required();
    m_train->add_option("--epochs", m_options.epochs, "Passes over the training images.")->default_val(120);
    m_train->add_option("--batch", m_options.batchSize, "Images per Adam step.")->default_val(128);
    m_train->add_option("--learning-rate", m_options.learningRate, "Adam's step size.")->default_val(2e-4);
    m_train->add_option("--validation", m_options.validationFraction, "Share held out for validation.")
        ->default_val(0.1);
    m_train->add_option("--patience", m_options.patience, "Epochs without a better validation MSE before stopping.")
        ->default_val(25);
    m_train->add_option("--seed", m_options.seed, "Seed of initialization, split and shuffles.")->default_val(1);
    m_train->add_option("--threads", m_options.threads, "Threads per batch.")->default_val(1);
    m_train->add_option("--latent", m_latent, "Latent features.")->default_val(100)->check(CLI::Range(1, 65536));
    m_train->add_option("--filters", m_filters, "Filters per convolution.")
        ->default_val(32)
        ->check(CLI::Range(1, 4096));
  }

  int runCollect() {
    // Both configs first, so a bad key stops before any stepping or writing.
    std::vector<core::ConfigOverride> overrides, testOverrides;
    for (const auto& text : m_sets) overrides.push_back(core::parseOverride(text, "--set"));
    testOverrides = overrides;
    for (const auto& text : m_testSets) testOverrides.push_back(core::parseOverride(text, "--test-set"));
    const core::InputLocation where{"", 0, 0, "--scene"};
    const core::RunConfig trainConfig = core::resolveSceneConfig(appCatalog(), m_scene, where, overrides);
    const core::RunConfig testConfig = core::resolveSceneConfig(appCatalog(), m_scene, where, testOverrides);
    const core::SceneEntry& scene = appCatalog().scene(trainConfig.sceneId, where);
    auto trainEnv = core::makeEnv(scene, trainConfig.scene);
    auto testEnv = core::makeEnv(scene, testConfig.scene);

    core::ImageCollectOptions options;
    options.trainImages = m_images;
    options.testImages = m_testImages;
    options.seed = m_seed;
    options.camera = m_camera;
    options.channel = m_channel;
    options.scale = static_cast<float>(m_scale);
    options.blanked = m_blank;
    options.every = m_every;
    std::string sceneText = "scene " + scene.id;
    for (const auto& text : m_sets) sceneText += " --set " + text;
    for (const auto& text : m_testSets) sceneText += " --test-set " + text;

    ProgressLine bar(stdoutIsTerminal());
    const auto start = std::chrono::steady_clock::now();
    const core::ImageDataset dataset =
        core::collectImages(*trainEnv, *testEnv, options, sceneText, [&](int done, int total) {
          if (done % 100 == 0 || done == total)
            bar.show(std::to_string(done) + "/" + std::to_string(total) + " images", double(done) / total);
        });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // One atomic write into the (created) folder.
    const std::filesystem::path folder = m_out;
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) throw core::InputError({m_out, 0, 0, "--out"}, "cannot create the folder: " + error.message());
    const std::size_t bytes = core::writeImageDataset(folder / kDatasetName, dataset);
    bar.line("collected " + std::to_string(dataset.train.cols()) + " training and " +
             std::to_string(dataset.test.cols()) + " test images of " + std::to_string(dataset.width) + "×" +
             std::to_string(dataset.height) + " in " + formatDuration(seconds) + " → " +
             (folder / kDatasetName).string() + " (" + fixed(bytes / 1048576.0, 3) + " MiB)");
    return kExitOk;
  }

  int runTrain() {
    // The dataset and the spec are checked before the run folder exists.
    std::filesystem::path data = m_data;
    if (std::filesystem::is_directory(data)) data /= kDatasetName;
    const core::ImageDataset dataset = core::readImageDataset(data);
    nn::AutoencoderSpec spec;
    spec.height = dataset.height;
    spec.width = dataset.width;
    spec.channels = dataset.channels;
    spec.latent = m_latent;
    spec.filters = m_filters;
    if (spec.height % 8 != 0 || spec.width % 8 != 0)
      throw core::InputError({data.string(), 0, 0, "height"},
                             "the autoencoder needs images whose sides are multiples of 8, got " +
                                 std::to_string(dataset.width) + "×" + std::to_string(dataset.height));

    core::AutoencoderRunOptions run;
    run.folder = m_out;
    run.train = m_options;
    run.spec = spec;
    run.dataSource = data.string();
    ProgressLine bar(stdoutIsTerminal());
    run.onBatch = [&](int epoch, int batch, int batches) {
      bar.show("epoch " + std::to_string(epoch) + "/" + std::to_string(m_options.epochs) + ", batch " +
                   std::to_string(batch) + "/" + std::to_string(batches),
               double(batch) / batches);
    };
    run.onEpoch = [&](const core::AutoencoderEpoch& e) {
      bar.line("epoch " + std::to_string(e.epoch) + ": train MSE " + fixed(e.trainMse, 5) + ", validation MSE " +
               fixed(e.validationMse, 5) + (e.best ? " (best)" : "") + ", " + fixed(e.seconds, 4) + " s");
    };
    const core::AutoencoderRunSummary summary = core::runAutoencoderTraining(dataset, run);
    std::cout << "best epoch " << summary.result.bestEpoch << " of " << summary.result.epochs.size()
              << (summary.result.stoppedEarly ? " (stopped early)" : "") << ": validation MSE "
              << fixed(summary.result.bestValidationMse, 5) << "; test MSE " << fixed(summary.testMse, 5) << " on "
              << dataset.test.cols() << " test images; " << fixed(summary.secondsPerEpoch, 4) << " s per epoch ("
              << fixed(summary.secondsPer1000Images, 4) << " s per 1000 images); wrote " << summary.encoderPath.string()
              << std::endl;
    return kExitOk;
  }

  CLI::App* m_collect = nullptr;
  CLI::App* m_train = nullptr;
  std::string m_scene, m_camera, m_out, m_data;
  std::vector<std::string> m_sets, m_testSets, m_blank;
  int m_images = 18000, m_testImages = 2000, m_channel = 0, m_every = 1, m_latent = 100, m_filters = 32;
  std::uint64_t m_seed = 1;
  double m_scale = 1.0;
  core::AutoencoderTrainOptions m_options;
};

}  // namespace

std::unique_ptr<Command> makeAutoencoderCommand() { return std::make_unique<AutoencoderCommand>(); }

}  // namespace dojo::app
