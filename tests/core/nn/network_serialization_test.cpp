// Network save/load: bitwise round trip (BatchNorm statistics included), and every kind of bad file —
// truncated, corrupted, version or architecture mismatch — throws InputError and leaves the network as it was.
#include <gtest/gtest.h>

#include <cstring>

#include "core/base/input_error.h"
#include "core/nn/network.h"
#include "gradient_check.h"

namespace dojo::nn {
namespace {

using testing::randomMatrix;

MlpSpec batchNormSpec() {
  MlpSpec spec;
  spec.inputSize = 3;
  spec.hidden = {6, 5};
  spec.outputSize = 2;
  spec.normalization = Normalization::BatchNorm;
  spec.activation = Activation::Relu;
  return spec;
}

// A network whose BatchNorm statistics moved away from their defaults, and its saved bytes.
struct Saved {
  Network network;
  std::string bytes;
};

Saved trainedAndSaved(std::uint64_t seed) {
  core::Rng rng(seed);
  Saved saved{Network(batchNormSpec(), rng), {}};
  for (int i = 0; i < 3; ++i) saved.network.forward(randomMatrix(3, 8, rng, 2.0), true);
  core::BinaryWriter out;
  saved.network.save(out);
  saved.bytes = out.bytes();
  return saved;
}

TEST(NetworkSerialization, RoundTripGivesBitwiseIdenticalPredictions) {
  Saved saved = trainedAndSaved(1);
  core::Rng other(99);
  Network loaded(batchNormSpec(), other);
  core::BinaryReader in(saved.bytes, "net.bin");
  loaded.load(in);
  EXPECT_TRUE(in.atEnd());
  EXPECT_EQ(loaded.parameters(), saved.network.parameters());

  core::Rng rng(2);
  const Matrix x = randomMatrix(3, 7, rng);
  const Matrix expected = saved.network.forward(x, false);  // evaluation mode reads the running statistics
  const Matrix actual = loaded.forward(x, false);
  EXPECT_EQ(std::memcmp(expected.data(), actual.data(), sizeof(float) * expected.size()), 0);

  // Saving the loaded network reproduces the file byte for byte.
  core::BinaryWriter again;
  loaded.save(again);
  EXPECT_EQ(again.bytes(), saved.bytes);
}

TEST(NetworkSerialization, RoundTripThroughAContainerFile) {
  Saved saved = trainedAndSaved(3);
  core::BinaryWriter out;
  saved.network.save(out);
  const std::string file = out.container("DOJONET1", 1);
  core::Rng rng(4);
  Network loaded(batchNormSpec(), rng);
  core::BinaryReader in = core::BinaryReader::fromContainer(file, "net.bin", "DOJONET1", 1, 1);
  loaded.load(in);
  EXPECT_EQ(loaded.parameters(), saved.network.parameters());
}

TEST(NetworkSerialization, EveryTruncationThrowsInputErrorAndChangesNothing) {
  Saved saved = trainedAndSaved(5);
  core::Rng rng(6);
  Network target(batchNormSpec(), rng);
  const Vector before = target.parameters();
  const Matrix x = randomMatrix(3, 4, rng);
  const Matrix outputBefore = target.forward(x, false);
  for (std::size_t length = 0; length < saved.bytes.size(); ++length) {
    core::BinaryReader in(saved.bytes.substr(0, length), "net.bin");
    EXPECT_THROW(target.load(in), core::InputError) << "length " << length;
  }
  EXPECT_EQ(target.parameters(), before);
  EXPECT_EQ(target.forward(x, false), outputBefore);
}

TEST(NetworkSerialization, CorruptBytesNeverCrash) {
  Saved saved = trainedAndSaved(7);
  core::Rng rng(8);
  Network target(batchNormSpec(), rng);
  // Flip single bytes all over the file: each load either succeeds or throws InputError.
  int rejected = 0;
  for (std::size_t position = 0; position < saved.bytes.size(); position += 3) {
    std::string bytes = saved.bytes;
    bytes[position] = static_cast<char>(bytes[position] ^ 0x5A);
    core::BinaryReader in(bytes, "net.bin");
    try {
      target.load(in);
    } catch (const core::InputError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(NetworkSerialization, ArchitectureMismatchNamesTheProblem) {
  Saved saved = trainedAndSaved(9);
  core::Rng rng(10);

  MlpSpec wider = batchNormSpec();
  wider.hidden = {6, 7};
  Network widerNetwork(wider, rng);
  core::BinaryReader in(saved.bytes, "net.bin");
  try {
    widerNetwork.load(in);
    FAIL() << "expected InputError";
  } catch (const core::InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("net.bin"), std::string::npos) << text;
    EXPECT_NE(text.find("layer 3"), std::string::npos) << text;
    EXPECT_NE(text.find("linear 6→5"), std::string::npos) << text;
    EXPECT_NE(text.find("linear 6→7"), std::string::npos) << text;
  }

  MlpSpec shorter = batchNormSpec();
  shorter.hidden = {6};
  Network shorterNetwork(shorter, rng);
  core::BinaryReader in2(saved.bytes, "net.bin");
  try {
    shorterNetwork.load(in2);
    FAIL() << "expected InputError";
  } catch (const core::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("layers"), std::string::npos) << error.what();
  }

  MlpSpec layerNorm = batchNormSpec();
  layerNorm.normalization = Normalization::LayerNorm;
  Network layerNormNetwork(layerNorm, rng);
  core::BinaryReader in3(saved.bytes, "net.bin");
  EXPECT_THROW(layerNormNetwork.load(in3), core::InputError);
}

TEST(NetworkSerialization, UnknownFormatVersionIsRejected) {
  Saved saved = trainedAndSaved(11);
  std::string bytes = saved.bytes;
  bytes[0] = 7;  // the format version is the first field
  core::BinaryReader in(bytes, "net.bin");
  EXPECT_THROW(saved.network.load(in), core::InputError);
}

}  // namespace
}  // namespace dojo::nn
