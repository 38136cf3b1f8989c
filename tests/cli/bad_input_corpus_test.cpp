// The bad-input corpus (tests/testdata/bad): every case exits with 2 and one stderr line naming
// the file, line and key, writes nothing outside the output folder it was given and leaves no run
// folder that looks complete. The cases and their expected text are listed in manifest.txt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>

#include "bad_input_generators.h"
#include "bad_input_manifest.h"
#include "process_runner.h"

namespace dojo::cli_test {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(DOJO_TESTDATA_DIR) / "bad";

// What a file or folder looked like: kind, size and modification time.
struct Entry {
  bool folder = false;
  std::uintmax_t size = 0;
  fs::file_time_type modified;
  bool operator==(const Entry& other) const {
    // A folder's time changes when a file in it comes and goes again (a lock); that leaves nothing.
    return folder == other.folder && size == other.size && (folder || modified == other.modified);
  }
};
using Tree = std::map<fs::path, Entry>;

// Every entry under `root`, by path relative to it.
Tree snapshot(const fs::path& root) {
  Tree tree;
  for (const auto& item : fs::recursive_directory_iterator(root)) {
    Entry e;
    e.folder = item.is_directory();
    e.size = e.folder ? 0 : item.file_size();
    e.modified = item.last_write_time();
    tree[fs::relative(item.path(), root)] = e;
  }
  return tree;
}

// The value of `--out` among the arguments, if any.
std::optional<std::string> outArgument(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--out") return args[i + 1];
  return std::nullopt;
}

// Sets an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : m_name(name) {
    if (const char* old = std::getenv(name)) m_old = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (m_old)
      ::setenv(m_name, m_old->c_str(), 1);
    else
      ::unsetenv(m_name);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* m_name;
  std::optional<std::string> m_old;
};

// One test per manifest line. The scratch folder holds HOME, TMPDIR and, three folders down, the
// working copy of the corpus, so paths that climb out of it still land where the test looks.
class BadInputCase : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(BadInputCase, ExitsTwoWithOneLineNamingTheProblem) {
  const CorpusCase& c = GetParam();
  ScratchDir scratch;
  const fs::path work = scratch / "up1/up2/up3/work";
  fs::create_directories(work);
  fs::create_directories(scratch / "home");
  fs::create_directories(scratch / "tmp");
  const ScopedEnv home("HOME", (scratch / "home").string());
  const ScopedEnv tmp("TMPDIR", (scratch / "tmp").string());
  fs::copy(kCorpus, work, fs::copy_options::recursive);
  for (const auto& step : c.setup) runSetupStep(step, work);

  const Tree before = snapshot(scratch.path());
  const ProcessResult result = runRobodojo(c.args, work);
  const Tree after = snapshot(scratch.path());

  EXPECT_EQ(result.signal, 0) << "crashed";
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(result.err.empty());
  if (!result.err.empty()) {
    EXPECT_EQ(result.err.back(), '\n');
  }
  EXPECT_NE(result.err.find(c.expected), std::string::npos) << "stderr: " << result.err << "expected: " << c.expected;

  // A bad input never starts a run, and changes nothing outside the output folder it names; what
  // it left there must not look like a finished run.
  EXPECT_FALSE(fs::exists(work / "runs"));
  const auto out = outArgument(c.args);
  const fs::path outFolder = out ? fs::relative(fs::weakly_canonical(work / *out), scratch.path()) : fs::path();
  auto insideOut = [&](const fs::path& p) {
    if (!out) return false;
    const auto [end, _] = std::mismatch(outFolder.begin(), outFolder.end(), p.begin(), p.end());
    return end == outFolder.end();
  };
  for (const auto& [path, entry] : after) {
    const auto was = before.find(path);
    if (was != before.end() && was->second == entry) continue;
    if (was == before.end() && insideOut(path)) {
      EXPECT_NE(path.filename(), "summary.json") << path << ": a refused input left a finished run";
      continue;
    }
    ADD_FAILURE() << path << (was == before.end() ? " was created" : " was changed");
  }
  for (const auto& [path, entry] : before)
    if (!after.count(path)) ADD_FAILURE() << path << " was removed";
}

INSTANTIATE_TEST_SUITE_P(Manifest, BadInputCase, ::testing::ValuesIn(readManifest(kCorpus / "manifest.txt")),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) { return info.param.name; });

TEST(BadInputCorpus, ManifestHasEnoughCases) { EXPECT_GE(readManifest(kCorpus / "manifest.txt").size(), 200u); }

TEST(BadInputCorpus, EveryCorpusFileIsUsedByACase) {
  std::string allWords;
  for (const auto& c : readManifest(kCorpus / "manifest.txt")) {
    for (const auto& a : c.args) allWords += " " + a + " ";
    for (const auto& step : c.setup)
      for (const auto& a : step.args) allWords += " " + a + " ";
  }
  // Files that corpus files name (a maze named by a run config, a URDF by a scene file) count too.
  std::string corpusText;
  for (const auto& entry : fs::directory_iterator(kCorpus))
    if (entry.is_regular_file() && entry.path().extension() != ".txt" && entry.path().extension() != ".md")
      corpusText += readText(entry.path());
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.txt" || name == "README.md") continue;
    // A file is used when a case names it, or a path inside it (folder/file), or a corpus file does.
    const bool used = allWords.find(" " + name + " ") != std::string::npos ||
                      allWords.find(" " + name + "/") != std::string::npos ||
                      corpusText.find(": " + name) != std::string::npos;
    EXPECT_TRUE(used) << name << " is not used by any case";
  }
}

}  // namespace
}  // namespace dojo::cli_test
