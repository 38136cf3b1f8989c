// `robodojo plots` end to end: a short run's plots exported by the studio's exporter without a
// window; a missing run folder exits with 2 and one line naming it.
#include <gtest/gtest.h>

#include <fstream>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

// The first bytes of a file.
std::string head(const std::filesystem::path& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string text(bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

TEST(CliPlots, ExportsEveryPlotOfARunInEachFormat) {
  if (!robodojoHasPlotsCommand()) GTEST_SKIP() << "built without the studio";
  ScratchDir dir;
  const ProcessResult train =
      runRobodojo({"train", "--scene", "cartpole", "--algo", "ppo", "--steps", "2048", "--out", "run"}, dir.path());
  ASSERT_EQ(train.exitCode, 0) << train.err;
  const ProcessResult plots = runRobodojo({"plots", "run", "--out", "figures", "--smoothing", "0.9"}, dir.path());
  ASSERT_EQ(plots.exitCode, 0) << plots.err;
  const std::filesystem::path figures = dir / "figures";
  EXPECT_EQ(head(figures / "rollout_ep_return.png", 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(head(figures / "rollout_ep_return.pdf", 5), "%PDF-");
  EXPECT_NE(head(figures / "rollout_ep_return.svg", 400).find("<svg"), std::string::npos);
  EXPECT_EQ(head(figures / "rollout_ep_return.csv", 4), "run,");
}

TEST(CliPlots, AMissingRunFolderIsBadInput) {
  if (!robodojoHasPlotsCommand()) GTEST_SKIP() << "built without the studio";
  ScratchDir dir;
  const ProcessResult plots = runRobodojo({"plots", "no_such_run", "--out", "figures"}, dir.path());
  EXPECT_EQ(plots.exitCode, 2) << plots.err;
  EXPECT_NE(plots.err.find("no_such_run: no such run folder"), std::string::npos) << plots.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "figures"));
}

}  // namespace
}  // namespace dojo::cli_test
