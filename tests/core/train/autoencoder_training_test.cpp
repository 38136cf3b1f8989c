// The autoencoder's data path: dataset and model files (round trips, corrupt files naming the file
// and field), training (MSE falls, early stopping stops, same seed same bits), the run folder, image
// collection from a random agent and the frozen-encoder observation wrapper.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/env/encoded_observation_env.h"
#include "core/train/autoencoder_run.h"
#include "core/train/encoder_observation.h"
#include "core/train/image_collection.h"

namespace dojo::core {
namespace {

namespace fs = std::filesystem;

// A fresh empty folder under the system temp folder.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dojo_autoencoder_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// 16 × 16 images of a bright square at a random place on a dark floor: learnable structure.
Eigen::MatrixXf squares(int count, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXf images = Eigen::MatrixXf::Constant(256, count, 0.1f);
  for (int i = 0; i < count; ++i) {
    const int x0 = static_cast<int>(rng.integer(11)), y0 = static_cast<int>(rng.integer(11));
    for (int y = y0; y < y0 + 5; ++y)
      for (int x = x0; x < x0 + 5; ++x) images(y * 16 + x, i) = 0.9f;
  }
  return images;
}

const nn::AutoencoderSpec kSmall{.height = 16, .width = 16, .channels = 1, .filters = 4, .latent = 8};

// Expects `call` to throw InputError whose text names every one of `parts`.
template <class Call>
void expectInputError(Call call, std::initializer_list<std::string> parts) {
  try {
    call();
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    for (const auto& part : parts) EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
  }
}

TEST(ImageDataset, RoundTripsAndRejectsCorruptFiles) {
  const fs::path dir = scratch("dataset");
  ImageDataset d;
  d.height = d.width = 16;
  d.train = squares(20, 1);
  d.test = squares(5, 2);
  d.scale = 0.5f;
  d.source = "squares";
  writeImageDataset(dir / "a.dataset", d);
  const ImageDataset back = readImageDataset(dir / "a.dataset");
  EXPECT_EQ(back.train, d.train);
  EXPECT_EQ(back.test, d.test);
  EXPECT_EQ(back.scale, 0.5f);
  EXPECT_EQ(back.source, "squares");
  // A flipped byte fails the checksum; a truncated file is short; both name the file.
  std::string bytes = readWholeFile(dir / "a.dataset");
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5A;
  writeFileAtomically(dir / "flipped.dataset", flipped);
  expectInputError([&] { readImageDataset(dir / "flipped.dataset"); }, {"flipped.dataset"});
  writeFileAtomically(dir / "short.dataset", bytes.substr(0, bytes.size() - 7));
  expectInputError([&] { readImageDataset(dir / "short.dataset"); }, {"short.dataset"});
  expectInputError([&] { readImageDataset(dir / "missing.dataset"); }, {"missing.dataset"});
  // A value that is not finite is refused on write (and so never reaches a file).
  d.train(3, 3) = std::nanf("");
  expectInputError([&] { writeImageDataset(dir / "nan.dataset", d); }, {"train", "finite"});
}

TEST(AutoencoderFile, RoundTripsAndNamesTheBadField) {
  const fs::path dir = scratch("model");
  AutoencoderModel model = AutoencoderModel::create(kSmall, 4);
  model.inputScale = 0.25f;
  writeAutoencoderFile(dir / "m.ae", model);
  AutoencoderModel back = readAutoencoderFile(dir / "m.ae");
  EXPECT_EQ(back.encoder.parameters(), model.encoder.parameters());
  EXPECT_EQ(back.decoder.parameters(), model.decoder.parameters());
  EXPECT_EQ(back.inputScale, 0.25f);
  EXPECT_EQ(back.spec.latent, 8);
  const Eigen::MatrixXf x = squares(3, 5);
  EXPECT_EQ(back.reconstruct(x), model.reconstruct(x));

  // Not an autoencoder file at all.
  writeFileAtomically(dir / "text.ae", "hello, this is not a model file at all");
  expectInputError([&] { readAutoencoderFile(dir / "text.ae"); }, {"text.ae"});
  // A valid container whose height is not a multiple of 8.
  BinaryWriter bad;
  for (int v : {12, 16, 1, 4, 8}) bad.write<std::int32_t>(v);
  writeFileAtomically(dir / "height.ae", bad.container("DOJOAENC", 1));
  expectInputError([&] { readAutoencoderFile(dir / "height.ae"); }, {"height.ae", "height"});
  // Networks that do not match the spec: the encoder field is named.
  BinaryWriter mismatch;
  for (int v : {16, 16, 1, 4, 9}) mismatch.write<std::int32_t>(v);
  mismatch.write<float>(0.1f);
  mismatch.write<float>(1.0f);
  BinaryWriter encoder;
  model.encoder.save(encoder);
  mismatch.writeBlob(encoder.bytes());
  writeFileAtomically(dir / "mismatch.ae", mismatch.container("DOJOAENC", 1));
  expectInputError([&] { readAutoencoderFile(dir / "mismatch.ae"); }, {"mismatch.ae", "encoder"});
}

TEST(AutoencoderTrainer, ReducesTheReconstructionErrorAndIsDeterministic) {
  const Eigen::MatrixXf images = squares(160, 7);
  AutoencoderTrainOptions options{.epochs = 30, .batchSize = 16, .learningRate = 3e-3, .patience = 0, .seed = 3};
  AutoencoderModel model = AutoencoderModel::create(kSmall, options.seed);
  const double before = reconstructionMse(model, images);
  const AutoencoderTrainResult result = trainAutoencoder(model, images, options);
  ASSERT_EQ(result.epochs.size(), 30u);
  EXPECT_EQ(result.trainImages, 144);
  EXPECT_EQ(result.validationImages, 16);
  // The squares cover 25 of 256 pixels: predicting the mean image alone leaves ≈ 0.05; the
  // autoencoder must do much better than the untrained network and than that.
  const double after = reconstructionMse(model, squares(40, 99));
  EXPECT_LT(after, 0.25 * before) << before << " → " << after;
  EXPECT_LT(result.bestValidationMse, 0.03);
  // The kept weights are the best epoch's: their validation MSE is the minimum of the curve.
  double minimum = INFINITY;
  for (const auto& e : result.epochs) minimum = std::min(minimum, e.validationMse);
  EXPECT_EQ(result.bestValidationMse, minimum);

  AutoencoderModel again = AutoencoderModel::create(kSmall, options.seed);
  trainAutoencoder(again, images, options);
  EXPECT_EQ(again.encoder.parameters(), model.encoder.parameters());
  EXPECT_EQ(again.decoder.parameters(), model.decoder.parameters());
}

TEST(AutoencoderTrainer, EarlyStoppingStopsWhenValidationStopsImproving) {
  // A step so small that no weight moves: the validation MSE never improves after epoch 1, so
  // patience 3 stops after epoch 4 of 50.
  const Eigen::MatrixXf images = squares(40, 2);
  AutoencoderModel model = AutoencoderModel::create(kSmall, 1);
  const AutoencoderTrainResult result =
      trainAutoencoder(model, images, {.epochs = 50, .batchSize = 8, .learningRate = 1e-30, .patience = 3});
  EXPECT_TRUE(result.stoppedEarly);
  EXPECT_EQ(result.epochs.size(), 4u);
  EXPECT_EQ(result.bestEpoch, 1);
}

TEST(AutoencoderTrainer, RejectsBadOptions) {
  AutoencoderModel model = AutoencoderModel::create(kSmall, 1);
  const Eigen::MatrixXf images = squares(10, 1);
  expectInputError([&] { trainAutoencoder(model, images, {.epochs = 0}); }, {"--epochs"});
  expectInputError([&] { trainAutoencoder(model, images, {.validationFraction = 1.0}); }, {"--validation"});
  expectInputError([&] { trainAutoencoder(model, squares(1, 1), {}); }, {"images"});
}

TEST(AutoencoderRun, WritesLossCurvesModelAndSummary) {
  const fs::path dir = scratch("run");
  ImageDataset d;
  d.height = d.width = 16;
  d.train = squares(40, 1);
  d.test = squares(8, 2);
  AutoencoderRunOptions options;
  options.folder = dir / "run";
  options.spec = kSmall;
  options.train = {.epochs = 3, .batchSize = 8, .learningRate = 1e-3, .patience = 0};
  const AutoencoderRunSummary summary = runAutoencoderTraining(d, options);
  EXPECT_TRUE(isAutoencoderRun(options.folder));
  const AutoencoderLossCurves curves = readAutoencoderLoss(options.folder);
  ASSERT_EQ(curves.epoch.size(), 3u);
  EXPECT_NEAR(curves.validationMse[2], summary.result.epochs[2].validationMse, 1e-9);
  AutoencoderModel written = readAutoencoderFile(summary.encoderPath);
  EXPECT_NEAR(reconstructionMse(written, d.test), summary.testMse, 1e-12);
  EXPECT_TRUE(fs::exists(options.folder / kAutoencoderSummaryFile));
  // The figure: 8 rows of two 48-pixel tiles (zoom 3) with 2-pixel gaps.
  const std::string figure = readWholeFile(options.folder / kAutoencoderFigureFile);
  EXPECT_EQ(figure.rfind("P5\n102 402\n255\n", 0), 0u) << figure.substr(0, 20);
  EXPECT_EQ(figure.size(), std::string("P5\n102 402\n255\n").size() + 102u * 402u);
  EXPECT_GT(summary.secondsPer1000Images, 0.0);
  // A second run into the same folder is refused before anything changes.
  expectInputError([&] { runAutoencoderTraining(d, options); }, {"--out"});
}

// A tiny scene whose observation is a {2, 16, 16} image: channel 0 a square that moves with the
// action, channel 1 a constant "width" at pixel [0, 0]; episodes last 5 steps.
class SquareEnv final : public Env {
 public:
  SquareEnv() {
    m_observation = Space::box(Eigen::VectorXf::Zero(512), Eigen::VectorXf::Ones(512), {2, 16, 16});
    m_action = Space::discrete(11);
  }
  const Space& observationSpace() const override { return m_observation; }
  const Space& actionSpace() const override { return m_action; }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_terms; }
  void reset(std::optional<std::uint64_t>, Eigen::VectorXf& observation) override {
    m_x = 0;
    m_t = 0;
    draw(observation);
  }
  void step(const Eigen::VectorXf& action, StepResult& out) override {
    m_x = static_cast<int>(action[0]);
    ++m_t;
    draw(out.observation);
    out.reward = 0;
    out.terminated = m_t >= 5;
    out.truncated = false;
  }
  std::string snapshot() const override { return std::to_string(m_x); }
  void restore(const std::string& s) override { m_x = std::stoi(s); }

 private:
  void draw(Eigen::VectorXf& o) const {
    o = Eigen::VectorXf::Zero(512);
    for (int y = 4; y < 9; ++y)
      for (int x = m_x; x < m_x + 5; ++x) o[y * 16 + x] = 1.0f;
    o[256] = 0.3f;
  }
  Space m_observation, m_action;
  std::vector<RewardTermSpec> m_terms;
  int m_x = 0, m_t = 0;
};

TEST(ImageCollection, TakesTheImageChannelOfARandomAgent) {
  SquareEnv train, test;
  ImageCollectOptions options{.trainImages = 30, .testImages = 6, .seed = 2, .scale = 2.0f};
  int calls = 0;
  const ImageDataset d = collectImages(train, test, options, "squares", [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 36);
  EXPECT_EQ(d.height, 16);
  EXPECT_EQ(d.train.cols(), 30);
  EXPECT_EQ(d.test.cols(), 6);
  EXPECT_EQ(d.scale, 2.0f);
  // Every image is one 5 × 5 square at value 2, nothing of channel 1.
  for (Eigen::Index i = 0; i < d.train.cols(); ++i) EXPECT_FLOAT_EQ(d.train.col(i).sum(), 50.0f);
  // The same seed gives the same images; another channel is refused by name.
  SquareEnv again, againTest;
  EXPECT_EQ(collectImages(again, againTest, options, "squares").train, d.train);
  options.channel = 2;
  expectInputError([&] { collectImages(again, againTest, options, "squares"); }, {"--channel"});
  options.channel = 0;
  options.blanked = {"floor"};
  expectInputError([&] { collectImages(again, againTest, options, "squares"); }, {"--blank"});
}

TEST(EncodedObservationEnv, OutputEqualsTheEncoderForwardPlusTheWidth) {
  // The wrapped observation is [encoder(channel 0 · scale), channel 1's pixel [0, 0]] = 8 + 1 values.
  AutoencoderModel model = AutoencoderModel::create(kSmall, 6);
  model.inputScale = 0.5f;
  const fs::path dir = scratch("wrapper");
  writeAutoencoderFile(dir / "enc.ae", model);
  const ObservationSettings settings{.observation = "encoder", .encoderFile = (dir / "enc.ae").string()};
  SceneEntry entry;
  entry.id = "squares";
  entry.create = [](const ParamSet&) { return std::make_unique<SquareEnv>(); };
  auto env = makeEnv(entry, ParamSet(), observationWrapper(settings));
  ASSERT_EQ(env->observationSpace().flatSize(), 9);
  SquareEnv reference;
  Eigen::VectorXf raw, encoded;
  StepResult step, rawStep;
  env->reset(1, encoded);
  reference.reset(1, raw);
  Eigen::VectorXf action(1);
  action << 4.0f;
  env->step(action, step);
  reference.step(action, rawStep);
  const nn::Matrix expected = model.encoder.forward(rawStep.observation.head(256) * 0.5f);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(step.observation[i], expected(i, 0)) << i;
  EXPECT_EQ(step.observation[8], 0.3f);
  EXPECT_TRUE(step.terminated == rawStep.terminated);
  // The spaces a learner would be checked against match the wrapper's.
  const auto spaces = observedSpaces(settings, entry, {{reference.observationSpace(), reference.actionSpace()}});
  EXPECT_EQ(spaces[0].first.flatSize(), 9);
  // Bad settings: no file, a missing file, an encoder of another image size.
  EXPECT_FALSE(observationWrapper({.observation = "scene"}));
  expectInputError([&] { observationWrapper({.observation = "encoder"}); }, {"trainer.encoder_file"});
  expectInputError([&] { observationWrapper({.observation = "encoder", .encoderFile = "nope.ae"}); }, {"nope.ae"});
  AutoencoderModel big = AutoencoderModel::create({.height = 32, .width = 32, .filters = 2, .latent = 4}, 1);
  writeAutoencoderFile(dir / "big.ae", big);
  const EnvCopyWrapper mismatched =
      observationWrapper({.observation = "encoder", .encoderFile = (dir / "big.ae").string()});
  expectInputError([&] { makeEnv(entry, ParamSet(), mismatched); }, {"big.ae", "encoder_file"});
}

}  // namespace
}  // namespace dojo::core
