#pragma once
// Continuing a run from a chosen checkpoint, and forking a new run from one with edited parameters.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/train/run_config.h"
#include "core/train/session.h"

namespace dojo::core {

/// parent.json, written into a fork's folder: {"run", "run_path", "checkpoint", "step", "edits"}.
inline constexpr const char* kParentFileName = "parent.json";

/// One parameter whose value differs between two configs.
struct ConfigEdit {
  /// Section: "scene", "algorithm", "reward" or "trainer".
  std::string section;
  /// The key within the section.
  std::string key;
  /// The value in the first config.
  ParamValue oldValue;
  /// The value in the second config.
  ParamValue newValue;
};

/// Every key present in both configs whose value differs, in section and declaration order.
std::vector<ConfigEdit> configDifferences(const RunConfig& from, const RunConfig& to);

/// The resolved config stored in a checkpoint file (live edits up to it included); throws
/// InputError naming the file when it is unreadable or its config does not resolve in `catalog`.
RunConfig checkpointConfig(const Catalog& catalog, const std::filesystem::path& checkpoint);

/// Creates a new run in `forkDir` (missing or empty) that continues `checkpoint` of the run in
/// `parentDir` with `config`: the parent's logs up to the checkpoint are copied, a "fork" event is
/// appended, the checkpoint becomes the fork's first one, config.yaml holds `config` and
/// parent.json names the parent. Returns the resumed Session (not started) with every edit
/// queued as a live edit, so each is applied at the first safe point and recorded as a "param"
/// event. Throws InputError (and leaves no folder behind) when the checkpoint does not load,
/// `config` has another scene or algorithm, or it changes a Restart key. The session keeps `catalog`.
std::unique_ptr<Session> forkRun(const Catalog& catalog, const std::filesystem::path& parentDir,
                                 const std::filesystem::path& checkpoint, const RunConfig& config,
                                 const std::filesystem::path& forkDir);

/// Continues the run in `runDir` from `checkpoint` (empty: its newest checkpoint that loads).
/// A chosen older checkpoint discards the newer periodic ones (the run's future is forgotten, as
/// Session::resumeRun does); best.ckpt is first copied to step_<N>.ckpt. `overrides` (such as
/// trainer.steps for a finished run) are applied. Throws InputError when nothing can be resumed.
/// The session keeps `catalog`.
std::unique_ptr<Session> continueRun(const Catalog& catalog, const std::filesystem::path& runDir,
                                     const std::filesystem::path& checkpoint,
                                     const std::vector<ConfigOverride>& overrides = {});

}  // namespace dojo::core
