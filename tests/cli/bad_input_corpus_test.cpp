// The bad-input corpus (tests/testdata/bad): every case exits with 2 and one stderr line naming
// the file, line and key. The cases and their expected text are listed in manifest.txt.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "process_runner.h"

namespace dojo::cli_test {
namespace {

struct CorpusCase {
  std::string name;
  std::vector<std::string> args;
  std::string expected;
};

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  const auto end = text.find_last_not_of(" \t\r");
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

std::vector<CorpusCase> readManifest(const std::filesystem::path& path) {
  std::vector<CorpusCase> cases;
  for (const auto& line : readLines(path)) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto first = line.find('|');
    const auto second = line.find('|', first + 1);
    if (first == std::string::npos || second == std::string::npos)
      throw std::runtime_error("bad manifest line: " + line);
    CorpusCase c{trim(line.substr(0, first)), {}, trim(line.substr(second + 1))};
    std::stringstream words(line.substr(first + 1, second - first - 1));
    for (std::string word; words >> word;) c.args.push_back(word);
    cases.push_back(std::move(c));
  }
  return cases;
}

const std::filesystem::path kCorpus = std::filesystem::path(DOJO_TESTDATA_DIR) / "bad";

// One test per manifest line, each in its own scratch copy of the corpus.
class BadInputCase : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(BadInputCase, ExitsTwoWithOneLineNamingTheProblem) {
  const CorpusCase& c = GetParam();
  ScratchDir scratch;
  std::filesystem::copy(kCorpus, scratch.path(), std::filesystem::copy_options::recursive);
  const ProcessResult result = runRobodojo(c.args, scratch.path());
  EXPECT_EQ(result.signal, 0) << "crashed";
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_EQ(result.err.back(), '\n');
  EXPECT_NE(result.err.find(c.expected), std::string::npos) << "stderr: " << result.err << "expected: " << c.expected;
  // A bad input never starts a run.
  EXPECT_FALSE(std::filesystem::exists(scratch / "runs"));
}

INSTANTIATE_TEST_SUITE_P(Manifest, BadInputCase, ::testing::ValuesIn(readManifest(kCorpus / "manifest.txt")),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) { return info.param.name; });

TEST(BadInputCorpus, ManifestHasEnoughCases) { EXPECT_GE(readManifest(kCorpus / "manifest.txt").size(), 40u); }

TEST(BadInputCorpus, EveryCorpusFileIsUsedByACase) {
  std::string allArgs;
  for (const auto& c : readManifest(kCorpus / "manifest.txt"))
    for (const auto& a : c.args) allArgs += " " + a + " ";
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.txt" || name == "README.md") continue;
    EXPECT_NE(allArgs.find(" " + name + " "), std::string::npos) << name << " is not used by any case";
  }
}

}  // namespace
}  // namespace dojo::cli_test
