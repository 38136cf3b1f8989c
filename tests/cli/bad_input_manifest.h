#pragma once
// The bad-input corpus manifest (tests/testdata/bad/manifest.txt): one case per line,
// "name | robodojo arguments | expected stderr text [| setup step ; setup step ...]".

#include <filesystem>
#include <string>
#include <vector>

namespace dojo::cli_test {

/// One step that prepares a case's scratch folder before the run: a generator and its words.
struct SetupStep {
  std::string generator;
  std::vector<std::string> args;
};

/// One line of the manifest.
struct CorpusCase {
  std::string name;
  std::vector<std::string> args;
  std::string expected;
  /// Inputs made at test time (large or binary ones kept out of git), in order.
  std::vector<SetupStep> setup;
};

/// Reads the manifest; throws std::runtime_error naming the line for a malformed one.
std::vector<CorpusCase> readManifest(const std::filesystem::path& path);

}  // namespace dojo::cli_test
