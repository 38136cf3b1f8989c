#pragma once
// Shared helpers of the core/train tests (and of tests/integration/train, which runs them on the real
// scenes): scratch folders, a small fast run config, CSV comparison.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/train/run_config.h"

namespace dojo::core::testing {

/// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "dojo_train_test_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    m_path = pattern;
  }
  ~ScratchDir() {
    std::error_code error;
    std::filesystem::remove_all(m_path, error);
  }
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

 private:
  std::filesystem::path m_path;
};

/// A cartpole PPO run (real scene: for catalogs with scenes/) small enough to train in a fraction
/// of a second. `extraTrainer` holds "  key: value" lines for the trainer section; each replaces the
/// default line of its key (a key given twice is an error). No presets are involved, so the test
/// does not depend on them.
inline std::string smallRunYaml(long long steps = 1200, const std::string& extraTrainer = "") {
  const std::vector<std::string> defaults = {
      "  seed: 7",          "  steps: " + std::to_string(steps), "  n_envs: 2",           "  eval_every: 400",
      "  eval_episodes: 2", "  checkpoint_every: 400",           "  keep_checkpoints: 5", "  log_every: 0"};
  std::string trainer;
  for (const std::string& line : defaults) {
    const std::string key = line.substr(0, line.find(':') + 1);
    if (extraTrainer.rfind(key, 0) != 0 && extraTrainer.find("\n" + key) == std::string::npos) trainer += line + "\n";
  }
  return "scene:\n  id: cartpole\n  params: {max_episode_steps: 60}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 2, learning_rate: 0.001}\n"
         "trainer:\n" +
         trainer + extraTrainer;
}

/// Resolves YAML text into a RunConfig with the scenes and algorithms of `catalog` (no preset folder).
inline RunConfig configFromText(const Catalog& catalog, const std::string& text,
                                std::vector<ConfigOverride> overrides = {}) {
  RunConfigSources sources;
  sources.text = text;
  sources.textName = "test.yaml";
  sources.overrides = std::move(overrides);
  return resolveRunConfig(catalog, sources);
}

/// The lines of a text file.
inline std::vector<std::string> readLines(const std::filesystem::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// A CSV file's lines with the wall_time column removed (the only column allowed to differ).
inline std::vector<std::string> withoutWallTime(const std::filesystem::path& path) {
  const auto lines = readLines(path);
  if (lines.empty()) return lines;
  std::vector<std::string> header;
  std::stringstream hs(lines.front());
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::size_t column = header.size();
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == "wall_time") column = c;
  std::vector<std::string> out;
  for (const auto& line : lines) {
    std::stringstream ls(line);
    std::string kept;
    std::size_t c = 0;
    for (std::string cell; std::getline(ls, cell, ','); ++c)
      if (c != column) kept += cell + ",";
    out.push_back(kept);
  }
  return out;
}

/// Polls `done` every millisecond for up to 20 s; false on timeout.
inline bool waitUntil(const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return done();
}

}  // namespace dojo::core::testing
