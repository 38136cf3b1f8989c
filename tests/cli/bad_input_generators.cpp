#include "bad_input_generators.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>

#include "core/base/binary_io.h"
#include "core/train/checkpoint.h"
#include "process_runner.h"

namespace dojo::cli_test {
namespace {

namespace fs = std::filesystem;
using Words = std::vector<std::string>;

// Bounds checks on a step's words, so a typo in the manifest fails loudly.
void needWords(const SetupStep& step, std::size_t min, std::size_t max) {
  if (step.args.size() < min || step.args.size() > max)
    throw std::runtime_error("setup step '" + step.generator + "': expected " + std::to_string(min) + " to " +
                             std::to_string(max) + " words");
}

long long number(const std::string& text) { return std::stoll(text); }

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string repeated(const std::string& item, long long count, const std::string& separator) {
  std::string out;
  out.reserve(static_cast<std::size_t>(count) * (item.size() + separator.size()));
  for (long long i = 0; i < count; ++i) out += (i > 0 ? separator : "") + item;
  return out;
}

// Billion laughs: level k is a list of ten aliases of level k-1, so level L stands for 10^L leaves.
std::string aliasBomb(long long levels) {
  std::string text = "scene: {id: cartpole}\nlaughs:\n  l0: &l0 [" + repeated("lol", 10, ", ") + "]\n";
  for (long long k = 1; k <= levels; ++k)
    text += "  l" + std::to_string(k) + ": &l" + std::to_string(k) + " [" +
            repeated("*l" + std::to_string(k - 1), 10, ", ") + "]\n";
  return text;
}

// A manifest word with '~' standing for a space (words are split on spaces).
std::string spaced(std::string word) {
  std::replace(word.begin(), word.end(), '~', ' ');
  return word;
}

// An offset from the start, or from the end when negative.
std::size_t offsetIn(const std::string& bytes, long long offset) {
  const long long at = offset < 0 ? static_cast<long long>(bytes.size()) + offset : offset;
  if (at < 0 || at >= static_cast<long long>(bytes.size())) throw std::runtime_error("offset outside the file");
  return static_cast<std::size_t>(at);
}

// Container layout (core/base/binary_io.h): magic 8, version u32, payload size u64, checksum u64.
constexpr std::size_t kSizeAt = 12, kChecksumAt = 20, kPayloadAt = 28;

void reseal(std::string& bytes) {
  if (bytes.size() < kPayloadAt) throw std::runtime_error("reseal: not a container");
  const std::uint64_t size = bytes.size() - kPayloadAt;
  const std::uint64_t sum = core::checksum64(std::string_view(bytes).substr(kPayloadAt));
  std::memcpy(bytes.data() + kSizeAt, &size, sizeof size);
  std::memcpy(bytes.data() + kChecksumAt, &sum, sizeof sum);
}

void replaceAll(std::string& text, const std::string& from, const std::string& to, const std::string& what) {
  std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error(what + ": '" + from + "' not found");
  for (; at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
}

// Checkpoint surgery: read a real checkpoint, change one part, write it back with a valid checksum.
void editCheckpoint(const fs::path& file, const Words& args, const fs::path& folder) {
  core::CheckpointData data = core::readCheckpoint(file);
  const std::string& edit = args.at(1);
  if (edit == "config_replace") {
    replaceAll(data.configYaml, spaced(args.at(2)), spaced(args.at(3)), "checkpoint config");
  } else if (edit == "learner_from") {
    data.algorithmStates = core::readCheckpoint(folder / args.at(2)).algorithmStates;
  } else if (edit == "env_state_from") {
    data.envState = core::readCheckpoint(folder / args.at(2)).envState;
  } else if (edit == "learner_garbage") {
    for (auto& state : data.algorithmStates) state = "not a learner state";
  } else if (edit == "env_garbage") {
    data.envState = "not an env state";
  } else if (edit == "no_learners") {
    data.algorithmStates.clear();
  } else if (edit == "learner_truncate") {
    for (auto& state : data.algorithmStates) state.resize(state.size() / 2);
  } else {
    throw std::runtime_error("checkpoint: unknown edit '" + edit + "'");
  }
  writeBytes(file, core::encodeCheckpoint(data));
}

using Generator = std::function<void(const SetupStep&, const fs::path&)>;

const std::map<std::string, Generator>& generators() {
  static const std::map<std::string, Generator> table = {
      {"alias_bomb",
       [](const SetupStep& s, const fs::path& dir) {
         needWords(s, 2, 2);
         writeBytes(dir / s.args[0], aliasBomb(number(s.args[1])));
       }},
      {"deep_nesting",
       [](const SetupStep& s, const fs::path& dir) {
         // Flow sequences nested DEPTH deep as the value of trainer.steps.
         needWords(s, 2, 2);
         const long long depth = number(s.args[1]);
         writeBytes(dir / s.args[0], "scene: {id: cartpole}\ntrainer:\n  steps: " + repeated("[", depth, "") +
                                         repeated("]", depth, "") + "\n");
       }},
      {"deep_mapping",
       [](const SetupStep& s, const fs::path& dir) {
         // Flow mappings {a: {a: ... 1}} nested DEPTH deep under the trainer section.
         needWords(s, 2, 2);
         const long long depth = number(s.args[1]);
         writeBytes(dir / s.args[0], "scene: {id: cartpole}\ntrainer: " + repeated("{a: ", depth, "") + "1" +
                                         repeated("}", depth, "") + "\n");
       }},
      {"huge_list",
       [](const SetupStep& s, const fs::path& dir) {
         // A PPO config whose policy network has COUNT hidden layers of WIDTH units.
         needWords(s, 3, 3);
         writeBytes(dir / s.args[0], "scene: {id: cartpole}\nalgorithm:\n  id: ppo\n  params:\n    net_arch_pi: [" +
                                         repeated(s.args[2], number(s.args[1]), ", ") + "]\n");
       }},
      {"huge_file",
       [](const SetupStep& s, const fs::path& dir) {
         // MEGABYTES of comment lines, then a misspelt section on the last line.
         needWords(s, 2, 2);
         const std::string line = "# " + std::string(61, 'x') + "\n";
         const long long lines = number(s.args[1]) * (1 << 20) / static_cast<long long>(line.size());
         writeBytes(dir / s.args[0], "scene: {id: cartpole}\n" + repeated(line, lines, "") + "trainr: {steps: 1}\n");
       }},
      {"long_scalar",
       [](const SetupStep& s, const fs::path& dir) {
         // A scene id of CHARS letters.
         needWords(s, 2, 2);
         writeBytes(dir / s.args[0],
                    "scene:\n  id: " + std::string(static_cast<std::size_t>(number(s.args[1])), 'c') + "\n");
       }},
      {"binary",
       [](const SetupStep& s, const fs::path& dir) {
         // BYTES of seeded random garbage.
         needWords(s, 3, 3);
         std::mt19937 random(static_cast<std::uint32_t>(number(s.args[2])));
         std::string bytes(static_cast<std::size_t>(number(s.args[1])), '\0');
         for (char& c : bytes) c = static_cast<char>(random() & 0xff);
         writeBytes(dir / s.args[0], bytes);
       }},
      {"run",
       [](const SetupStep& s, const fs::path& dir) {
         // A real, finished training run: robodojo train ARGS --out DIR.
         needWords(s, 2, 64);
         Words args = {"train"};
         args.insert(args.end(), s.args.begin() + 1, s.args.end());
         args.insert(args.end(), {"--out", s.args[0]});
         const ProcessResult result = runRobodojo(args, dir);
         if (result.exitCode != 0) throw std::runtime_error("setup run failed: " + result.err);
       }},
      {"export",
       [](const SetupStep& s, const fs::path& dir) {
         // robodojo export RUN --format FORMAT --out FILE.
         needWords(s, 3, 3);
         const ProcessResult result =
             runRobodojo({"export", s.args[0], "--format", s.args[1], "--out", s.args[2]}, dir);
         if (result.exitCode != 0) throw std::runtime_error("setup export failed: " + result.err);
       }},
      {"copy",
       [](const SetupStep& s, const fs::path& dir) {
         needWords(s, 2, 2);
         fs::copy(dir / s.args[0], dir / s.args[1], fs::copy_options::recursive | fs::copy_options::overwrite_existing);
       }},
      {"remove",
       [](const SetupStep& s, const fs::path& dir) {
         needWords(s, 1, 1);
         if (fs::remove_all(dir / s.args[0]) == 0) throw std::runtime_error("remove: no " + s.args[0]);
       }},
      {"truncate",
       [](const SetupStep& s, const fs::path& dir) {
         // Keep the first KEEP bytes, or drop -KEEP from the end.
         needWords(s, 2, 2);
         std::string bytes = readText(dir / s.args[0]);
         const long long keep = number(s.args[1]);
         if (keep < 0 && static_cast<std::size_t>(-keep) > bytes.size())
           throw std::runtime_error("truncate: too short");
         bytes.resize(keep < 0 ? bytes.size() - static_cast<std::size_t>(-keep) : static_cast<std::size_t>(keep));
         writeBytes(dir / s.args[0], bytes);
       }},
      {"flip",
       [](const SetupStep& s, const fs::path& dir) {
         // Invert the byte at OFFSET (negative: from the end).
         needWords(s, 2, 2);
         std::string bytes = readText(dir / s.args[0]);
         bytes[offsetIn(bytes, number(s.args[1]))] ^= static_cast<char>(0xff);
         writeBytes(dir / s.args[0], bytes);
       }},
      {"reseal",
       [](const SetupStep& s, const fs::path& dir) {
         // Recompute a container's payload size and checksum, so a flipped payload reaches its parser.
         needWords(s, 1, 1);
         std::string bytes = readText(dir / s.args[0]);
         reseal(bytes);
         writeBytes(dir / s.args[0], bytes);
       }},
      {"replace",
       [](const SetupStep& s, const fs::path& dir) {
         // Replace every OLD by NEW in a text file ('~' in NEW stands for a space).
         needWords(s, 3, 3);
         std::string text = readText(dir / s.args[0]);
         replaceAll(text, spaced(s.args[1]), spaced(s.args[2]), s.args[0]);
         writeBytes(dir / s.args[0], text);
       }},
      {"checkpoint",
       [](const SetupStep& s, const fs::path& dir) {
         needWords(s, 2, 4);
         editCheckpoint(dir / s.args[0], s.args, dir);
       }},
  };
  return table;
}

}  // namespace

void runSetupStep(const SetupStep& step, const std::filesystem::path& folder) {
  const auto found = generators().find(step.generator);
  if (found == generators().end()) throw std::runtime_error("unknown setup generator '" + step.generator + "'");
  found->second(step, folder);
}

}  // namespace dojo::cli_test
