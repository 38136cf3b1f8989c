// Checkpoint files and run-folder logs: exact round trip, corruption detection, torn-line rollback.
#include "core/train/checkpoint.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/base/atomic_file.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;

CheckpointData sampleCheckpoint() {
  CheckpointData data;
  data.configYaml = "scene: {id: cartpole}\n";
  data.envSteps = 12;
  data.steps = 24;
  data.episodes = 3;
  data.updates = 2;
  data.wallTime = 1.25;
  Rng rng(99);
  rng.normal();  // leaves a spare normal in the state
  data.rng = rng.state();
  data.logLines = {4, 3, 2, 7};
  data.recentReturns = {10.0, 20.5, 9.0};
  data.lastEval = EvalResult{24, 2, 15.0, 1.5, 15.0, false, 0.0};
  data.algorithmStates = {std::string("learner\0state", 13)};
  data.envState = "env state";
  return data;
}

TEST(Checkpoint, RoundTripsEveryField) {
  ScratchDir dir;
  const CheckpointData data = sampleCheckpoint();
  writeCheckpoint(dir / "a.ckpt", data);
  const CheckpointData back = readCheckpoint(dir / "a.ckpt");
  EXPECT_EQ(back.configYaml, data.configYaml);
  EXPECT_EQ(back.envSteps, 12);
  EXPECT_EQ(back.steps, 24);
  EXPECT_EQ(back.episodes, 3);
  EXPECT_EQ(back.updates, 2);
  EXPECT_EQ(back.wallTime, 1.25);
  EXPECT_EQ(back.rng.words, data.rng.words);
  EXPECT_TRUE(back.rng.hasSpareNormal);
  EXPECT_EQ(back.rng.spareNormal, data.rng.spareNormal);
  EXPECT_EQ(back.logLines, data.logLines);
  EXPECT_EQ(back.recentReturns, data.recentReturns);
  ASSERT_TRUE(back.lastEval.has_value());
  EXPECT_EQ(back.lastEval->meanReturn, 15.0);
  EXPECT_FALSE(back.bestEval.has_value());
  EXPECT_EQ(back.algorithmStates, data.algorithmStates);
  EXPECT_EQ(back.envState, "env state");
}

// Plain (not atomic) writes: the corruption test writes many files and needs no fsync.
void writePlain(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(Checkpoint, EveryFlippedByteAndEveryTruncationIsRefused) {
  ScratchDir dir;
  const std::string bytes = encodeCheckpoint(sampleCheckpoint());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    writePlain(dir / "bad.ckpt", bad);
    EXPECT_THROW(readCheckpoint(dir / "bad.ckpt"), InputError) << "flipped byte " << i;
  }
  for (std::size_t size : {std::size_t{0}, std::size_t{5}, std::size_t{27}, bytes.size() / 2, bytes.size() - 1}) {
    writePlain(dir / "short.ckpt", bytes.substr(0, size));
    EXPECT_THROW(readCheckpoint(dir / "short.ckpt"), InputError) << "size " << size;
  }
  try {
    readCheckpoint(dir / "missing.ckpt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.ckpt"), std::string::npos);
  }
}

TEST(Checkpoint, NewestValidIsChosenAndCorruptOnesAreSkipped) {
  ScratchDir dir;
  RunDirectory run(dir.path());
  run.create({"h", "", "", ""});
  CheckpointData data = sampleCheckpoint();
  for (long long step : {100, 200, 300}) {
    data.steps = step;
    writeCheckpoint(run.stepCheckpointPath(step), data);
  }
  writeFileAtomically(run.stepCheckpointPath(300), "DOJOCKPT garbage");
  const auto [found, path] = readNewestValidCheckpoint(run);
  EXPECT_EQ(found.steps, 200);
  EXPECT_EQ(path.filename(), "step_200.ckpt");
  run.pruneCheckpoints(1);
  ASSERT_EQ(run.stepCheckpoints().size(), 1u);
  EXPECT_EQ(run.stepCheckpoints().front().first, 300);
  EXPECT_THROW(readNewestValidCheckpoint(run), InputError);
}

TEST(RunDirectory, ReopenRollsLogsBackAndDropsATornLine) {
  ScratchDir dir;
  {
    RunDirectory run(dir.path());
    run.create({"a,b", "x", "", ""});
    run.append(RunLog::Metrics, "1,2");
    run.append(RunLog::Metrics, "3,4");
    run.append(RunLog::Events, "{}");
    EXPECT_EQ(run.lineCounts()[0], 3u);
    EXPECT_EQ(run.lineCounts()[3], 1u);
  }
  // A torn write after the recorded lines, as a kill -9 mid-line would leave.
  {
    std::FILE* f = std::fopen((dir / "metrics.csv").c_str(), "ab");
    std::fputs("5,", f);
    std::fclose(f);
  }
  RunDirectory run(dir.path());
  run.reopen({2, 1, 0, 1});
  EXPECT_EQ(testing::readLines(dir / "metrics.csv"), (std::vector<std::string>{"a,b", "1,2"}));
  EXPECT_EQ(run.lineCounts()[0], 2u);
  run.append(RunLog::Metrics, "9,9");
  EXPECT_EQ(testing::readLines(dir / "metrics.csv"), (std::vector<std::string>{"a,b", "1,2", "9,9"}));
  EXPECT_EQ(readWholeFile(dir / "metrics.csv").back(), '\n');

  // A file shorter than recorded keeps what it has, minus its torn tail.
  {
    std::FILE* f = std::fopen((dir / "train.csv").c_str(), "ab");
    std::fputs("torn", f);
    std::fclose(f);
  }
  RunDirectory again(dir.path());
  again.reopen({10, 10, 10, 10});
  EXPECT_EQ(testing::readLines(dir / "train.csv"), (std::vector<std::string>{"x"}));
  EXPECT_EQ(again.lineCounts()[1], 1u);
}

TEST(RunDirectory, RefusesANonEmptyFolderForANewRun) {
  ScratchDir dir;
  EXPECT_NO_THROW(RunDirectory::requireFreshFolder(dir / "new", "--out"));
  EXPECT_NO_THROW(RunDirectory::requireFreshFolder(dir.path(), "--out"));
  writeFileAtomically(dir / "file.txt", "x");
  EXPECT_THROW(RunDirectory::requireFreshFolder(dir.path(), "--out"), InputError);
  EXPECT_THROW(RunDirectory::requireFreshFolder(dir / "file.txt", "--out"), InputError);
}

}  // namespace
}  // namespace dojo::core
