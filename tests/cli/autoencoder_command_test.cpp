// `robodojo autoencoder collect|train` and `trainer.observation: encoder` end to end on pong frames
// (64 × 64 grey): a dataset, a short training run folder, a DQN run observing through the encoder;
// bad datasets, bad encoder files and an encoder that does not fit the scene exit 2 with one line
// naming the file, and write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

namespace fs = std::filesystem;

void expectBadInput(const ProcessResult& result, const std::string& text) {
  EXPECT_EQ(result.signal, 0);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find(text), std::string::npos) << result.err;
}

// Pong as 64 × 64 grey single frames, as the autoencoder takes them.
const std::vector<std::string> kPongFrames = {"--set",          "grayscale=true", "--set",
                                              "screen_size=64", "--set",          "frame_stack=1"};

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A DQN run config over pong frames observing through `encoder`.
std::string encoderRun(const std::string& encoder, const std::string& scene = "pong") {
  return "scene:\n  id: " + scene +
         (scene == "pong" ? "\n  params: {grayscale: true, screen_size: 64, frame_stack: 1}" : "") +
         "\nalgorithm:\n  id: dqn\n  params: {extractor: mlp, learning_starts: 50, train_freq: 1, buffer_size: 1000, "
         "net_arch: [16]}\n"
         "trainer:\n  seed: 2\n  steps: 120\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n"
         "  observation: encoder\n  encoder_file: '" +
         encoder + "'\n";
}

TEST(CliAutoencoder, CollectTrainAndObserveThroughTheEncoder) {
  ScratchDir dir;
  const ProcessResult collect =
      runRobodojo(concat({"autoencoder", "collect", "--scene", "pong", "--scale", "0.00392157", "--images", "60",
                          "--test-images", "12", "--out", "data"},
                         kPongFrames),
                  dir.path());
  ASSERT_EQ(collect.exitCode, 0) << collect.err;
  EXPECT_NE(collect.out.find("60 training and 12 test images of 64×64"), std::string::npos) << collect.out;
  ASSERT_TRUE(fs::exists(dir / "data/images.dataset"));

  const ProcessResult train = runRobodojo({"autoencoder", "train", "data", "--out", "ae", "--epochs", "2", "--batch",
                                           "16", "--filters", "4", "--latent", "6"},
                                          dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;
  EXPECT_NE(train.out.find("test MSE"), std::string::npos) << train.out;
  EXPECT_TRUE(fs::exists(dir / "ae/encoder.ae"));
  EXPECT_TRUE(fs::exists(dir / "ae/summary.json"));
  std::ifstream loss(dir / "ae/loss.csv");
  std::string header, line;
  std::getline(loss, header);
  EXPECT_EQ(header, "epoch,train_mse,validation_mse,seconds");
  int rows = 0;
  while (std::getline(loss, line)) ++rows;
  EXPECT_EQ(rows, 2);
  // Again into the same folder: refused, nothing changed.
  expectBadInput(runRobodojo({"autoencoder", "train", "data", "--out", "ae"}, dir.path()), "--out");

  // A DQN run observing pong through the encoder: 6 latent features.
  writeText(dir / "run.yaml", encoderRun((dir / "ae/encoder.ae").string()));
  const ProcessResult run = runRobodojo({"train", "run.yaml", "--out", "run"}, dir.path());
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::ifstream config(dir / "run/config.yaml");
  const std::string text((std::istreambuf_iterator<char>(config)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("observation: encoder"), std::string::npos) << text;

  // The same encoder on cartpole (4 values, no image): exit 2 naming the encoder file, no run folder.
  writeText(dir / "cartpole.yaml", encoderRun((dir / "ae/encoder.ae").string(), "cartpole"));
  expectBadInput(runRobodojo({"train", "cartpole.yaml", "--out", "cartpole_run"}, dir.path()), "encoder.ae");
  EXPECT_FALSE(fs::exists(dir / "cartpole_run"));
}

TEST(CliAutoencoder, BadFilesExitWithTwo) {
  ScratchDir dir;
  // Datasets: missing, not a dataset; the run folder is not created.
  expectBadInput(runRobodojo({"autoencoder", "train", "missing.dataset", "--out", "ae"}, dir.path()),
                 "missing.dataset");
  writeText(dir / "junk.dataset", "this is not an image dataset");
  expectBadInput(runRobodojo({"autoencoder", "train", "junk.dataset", "--out", "ae"}, dir.path()), "junk.dataset");
  EXPECT_FALSE(fs::exists(dir / "ae"));
  // Encoder files: missing, corrupt, and observation: encoder without a file.
  writeText(dir / "missing.yaml", encoderRun("nope.ae"));
  expectBadInput(runRobodojo({"train", "missing.yaml", "--out", "r1"}, dir.path()), "nope.ae");
  writeText(dir / "junk.ae", "DOJOAENC but nothing after it");
  writeText(dir / "junk.yaml", encoderRun((dir / "junk.ae").string()));
  expectBadInput(runRobodojo({"train", "junk.yaml", "--out", "r2"}, dir.path()), "junk.ae");
  writeText(dir / "empty.yaml", encoderRun(""));
  expectBadInput(runRobodojo({"train", "empty.yaml", "--out", "r3"}, dir.path()), "encoder_file");
  EXPECT_FALSE(fs::exists(dir / "r1") || fs::exists(dir / "r2") || fs::exists(dir / "r3"));
  // Collect: a scene without images, an unknown camera flag value.
  expectBadInput(
      runRobodojo({"autoencoder", "collect", "--scene", "cartpole", "--images", "5", "--out", "c"}, dir.path()),
      "not an image");
  EXPECT_FALSE(fs::exists(dir / "c"));
}

}  // namespace
}  // namespace dojo::cli_test
