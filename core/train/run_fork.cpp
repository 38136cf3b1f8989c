// Forking and continuing runs from checkpoints.
//
// 1. A fork is a new run folder whose history up to the checkpoint is the parent's: the logs are
//    copied up to the line counts the checkpoint recorded, so plots of the fork start where the
//    parent was and a resume rolls back exactly as in the parent.
// 2. The fork's first checkpoint is the parent's, with one more events.jsonl line counted (the
//    "fork" event); its stored config stays the parent's, and the edits are submitted to the
//    resumed Session as live edits, so they are validated, applied and logged like any edit.
// 3. Restart keys cannot change in a fork: the learner and env states in the checkpoint were
//    built for their values.
#include "core/train/run_fork.h"

#include <fstream>
#include <system_error>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/train/checkpoint.h"
#include "core/train/json_text.h"
#include "core/train/stored_config.h"

namespace dojo::core {
namespace {

// The first `lines` complete lines of a log file; InputError when it has fewer.
std::string firstLines(const std::filesystem::path& path, std::uint64_t lines) {
  if (lines == 0) return {};
  std::string content;
  try {
    content = readWholeFile(path);
  } catch (const std::exception& e) {
    throw InputError({path.string()}, e.what());
  }
  std::size_t end = 0;
  for (std::uint64_t n = 0; n < lines; ++n) {
    const std::size_t newline = content.find('\n', end);
    if (newline == std::string::npos)
      throw InputError({path.string()}, "has " + std::to_string(n) + " complete lines but the checkpoint counts " +
                                            std::to_string(lines));
    end = newline + 1;
  }
  return content.substr(0, end);
}

// The config stored in an already read checkpoint.
RunConfig storedConfig(const Catalog& catalog, const CheckpointData& data, const std::filesystem::path& path) {
  return resolveStoredConfig(catalog, data, path);
}

// The JSON array of the edits for parent.json.
std::string editsJson(const std::vector<ConfigEdit>& edits) {
  std::string out = "[";
  for (const ConfigEdit& edit : edits) {
    JsonObject o;
    o.string("section", edit.section).string("key", edit.key);
    o.raw("old", jsonParamValue(edit.oldValue)).raw("new", jsonParamValue(edit.newValue));
    out += (out.size() > 1 ? "," : "") + o.str();
  }
  return out + "]";
}

}  // namespace

std::vector<ConfigEdit> configDifferences(const RunConfig& from, const RunConfig& to) {
  std::vector<ConfigEdit> edits;
  for (const std::string& section : RunConfig::sectionNames()) {
    const ParamSet& a = from.section(section);
    const ParamSet& b = to.section(section);
    for (const std::string& key : a.keys())
      if (b.has(key) && !(a.value(key) == b.value(key))) edits.push_back({section, key, a.value(key), b.value(key)});
  }
  return edits;
}

RunConfig checkpointConfig(const Catalog& catalog, const std::filesystem::path& checkpoint) {
  return storedConfig(catalog, readCheckpoint(checkpoint), checkpoint);
}

std::unique_ptr<Session> forkRun(const Catalog& catalog, const std::filesystem::path& parentDir,
                                 const std::filesystem::path& checkpoint, const RunConfig& config,
                                 const std::filesystem::path& forkDir) {
  // Check everything that can be checked before a file is written.
  RunDirectory::requireFreshFolder(forkDir, "fork folder");
  CheckpointData data = readCheckpoint(checkpoint);
  const RunConfig parentConfig = storedConfig(catalog, data, checkpoint);
  if (config.sceneId != parentConfig.sceneId || config.algorithmId != parentConfig.algorithmId)
    throw InputError({checkpoint.string()}, "a fork keeps the scene and algorithm of its parent (" +
                                                parentConfig.sceneId + " / " + parentConfig.algorithmId + ")");
  const std::vector<ConfigEdit> edits = configDifferences(parentConfig, config);
  std::string locked;
  for (const ConfigEdit& edit : edits) {
    const ParamSpec* spec = parentConfig.section(edit.section).spec(edit.key);
    if (spec && spec->when == ApplyWhen::Restart)
      locked += (locked.empty() ? "" : ", ") + edit.section + "." + edit.key;
  }
  if (!locked.empty())
    throw InputError({checkpoint.string()},
                     "a fork cannot change Restart parameters (" + locked + "); start a new run for that");

  std::error_code error;
  const RunDirectory parent(parentDir);
  const RunDirectory fork(forkDir);
  const std::filesystem::path relativeCheckpoint = std::filesystem::relative(checkpoint, parentDir, error);
  try {
    // The parent's history up to the checkpoint, then the fork event (counted in the new checkpoint).
    std::filesystem::create_directories(fork.checkpointsDir());
    for (int i = 0; i < kRunLogCount; ++i) {
      const auto log = static_cast<RunLog>(i);
      std::string text = firstLines(parent.logPath(log), data.logLines[static_cast<std::size_t>(i)]);
      if (log == RunLog::Events) {
        JsonObject o;
        o.integer("step", data.steps).string("type", "fork");
        o.string("parent_run", std::filesystem::absolute(parent.root(), error).filename().string());
        o.string("parent_checkpoint", relativeCheckpoint.string());
        o.number("wall_time", data.wallTime);
        text += o.str() + "\n";
        ++data.logLines[static_cast<std::size_t>(i)];
      }
      writeFileAtomically(fork.logPath(log), text);
    }
    writeCheckpoint(fork.stepCheckpointPath(data.steps), data);

    // What the fork is and where it comes from.
    writeFileAtomically(fork.configPath(), config.toYaml());
    JsonObject p;
    p.string("run", std::filesystem::absolute(parent.root(), error).filename().string());
    p.string("run_path", std::filesystem::absolute(parent.root(), error).string());
    p.string("checkpoint", relativeCheckpoint.string()).integer("step", data.steps);
    p.raw("edits", editsJson(edits));
    writeFileAtomically(forkDir / kParentFileName, p.str() + "\n");
    // A parent built from a scene file passes its copy on: the fork folder alone reproduces the fork.
    if (std::filesystem::is_regular_file(parentDir / "scene.yaml", error))
      writeFileAtomically(forkDir / "scene.yaml", readWholeFile(parentDir / "scene.yaml"));

    // Resume it and queue the edits; the worker applies them before its first step.
    std::unique_ptr<Session> session = Session::resumeRun(catalog, forkDir);
    for (const ConfigEdit& edit : edits) session->submitValue(edit.section, edit.key, edit.newValue);
    return session;
  } catch (...) {
    std::filesystem::remove_all(forkDir, error);
    throw;
  }
}

std::unique_ptr<Session> continueRun(const Catalog& catalog, const std::filesystem::path& runDir,
                                     const std::filesystem::path& checkpoint,
                                     const std::vector<ConfigOverride>& overrides) {
  if (checkpoint.empty()) return Session::resumeRun(catalog, runDir, overrides);

  // The chosen checkpoint must be intact before anything newer is given up.
  const CheckpointData data = readCheckpoint(checkpoint);
  const RunDirectory run(runDir);
  std::error_code error;
  for (const auto& [step, path] : run.stepCheckpoints())
    if (step > data.steps) std::filesystem::remove(path, error);
  const std::filesystem::path asStep = run.stepCheckpointPath(data.steps);
  if (!std::filesystem::equivalent(checkpoint, asStep, error)) {
    std::filesystem::copy_file(checkpoint, asStep, std::filesystem::copy_options::overwrite_existing, error);
    if (error) throw InputError({asStep.string()}, "cannot copy the checkpoint: " + error.message());
  }
  return Session::resumeRun(catalog, runDir, overrides);
}

}  // namespace dojo::core
