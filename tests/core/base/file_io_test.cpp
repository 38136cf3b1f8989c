// Atomic writes, line logs with torn tails, and checksummed binary containers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/text_match.h"

namespace dojo::core {
namespace {

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("dojo_base_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, WritesAndReplacesWithoutLeftovers) {
  const auto dir = freshDir("atomic");
  writeFileAtomically(dir / "a.txt", "first");
  writeFileAtomically(dir / "a.txt", "second");
  EXPECT_EQ(readWholeFile(dir / "a.txt"), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(writeFileAtomically(dir / "missing" / "b.txt", "x"), std::runtime_error);
}

TEST(LineAppender, TornTailIsTruncated) {
  const auto dir = freshDir("lines");
  {
    LineAppender log(dir / "m.csv");
    log.appendLine("a,b");
    log.appendLine("1,2");
  }
  { std::ofstream(dir / "m.csv", std::ios::app) << "3,"; }  // a crash mid-line
  EXPECT_TRUE(truncateTornTail(dir / "m.csv"));
  EXPECT_EQ(readWholeFile(dir / "m.csv"), "a,b\n1,2\n");
  EXPECT_FALSE(truncateTornTail(dir / "m.csv"));
  truncateToLines(dir / "m.csv", 1);
  EXPECT_EQ(readWholeFile(dir / "m.csv"), "a,b\n");
}

TEST(BinaryContainer, RoundTripAndCorruptionDetected) {
  BinaryWriter w;
  w.write<int>(7);
  w.writeString("hello");
  Eigen::MatrixXf m = Eigen::MatrixXf::Random(3, 2);
  w.writeMatrix(m);
  w.writeVector(std::vector<double>{1.5, 2.5});
  const std::string bytes = w.container("TESTFILE", 3);

  BinaryReader r = BinaryReader::fromContainer(bytes, "t.bin", "TESTFILE", 1, 3);
  EXPECT_EQ(r.read<int>(), 7);
  EXPECT_EQ(r.readString(), "hello");
  EXPECT_EQ(r.readMatrix<Eigen::MatrixXf>(3, 2), m);
  EXPECT_EQ(r.readVector<double>(), (std::vector<double>{1.5, 2.5}));
  EXPECT_TRUE(r.atEnd());
  EXPECT_THROW(r.read<int>(), InputError);

  std::string flipped = bytes;
  flipped[bytes.size() - 3] ^= 0x40;
  EXPECT_THROW(BinaryReader::fromContainer(flipped, "t.bin", "TESTFILE", 1, 3), InputError);
  EXPECT_THROW(BinaryReader::fromContainer(bytes.substr(0, bytes.size() - 1), "t.bin", "TESTFILE", 1, 3), InputError);
  EXPECT_THROW(BinaryReader::fromContainer(bytes, "t.bin", "OTHERFMT", 1, 3), InputError);
  EXPECT_THROW(BinaryReader::fromContainer(bytes, "t.bin", "TESTFILE", 4, 5), InputError);
  EXPECT_THROW(BinaryReader::fromContainer("", "t.bin", "TESTFILE", 1, 3), InputError);
}

TEST(BinaryReader, HugeLengthPrefixIsRefusedNotAllocated) {
  BinaryWriter w;
  w.write<std::uint64_t>(UINT64_MAX / 2);
  BinaryReader r(w.bytes(), "x.bin");
  EXPECT_THROW(r.readVector<double>(), InputError);
  BinaryWriter w2;
  w2.write<std::int64_t>(1LL << 40);
  w2.write<std::int64_t>(1LL << 40);
  BinaryReader r2(w2.bytes(), "x.bin");
  EXPECT_THROW(r2.readMatrix<Eigen::MatrixXf>(), InputError);
}

TEST(TextMatch, SuggestsCloseCandidatesOnly) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(closestMatch("learning_rte", {"learning_rate", "batch_size"}), "learning_rate");
  EXPECT_EQ(closestMatch("zzz", {"learning_rate", "batch_size"}), "");
  EXPECT_EQ(didYouMean("cartpol", {"cartpole", "pendulum"}), " (did you mean 'cartpole'?)");
}

}  // namespace
}  // namespace dojo::core
