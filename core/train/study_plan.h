#pragma once
// A study's grid expanded into cells with fully resolved run configs, and its runs (cell × seed),
// all validated against the ParamSpecs before any run starts.

#include <filesystem>
#include <string>
#include <vector>

#include "core/train/run_config.h"
#include "core/train/study_file.h"

namespace dojo::core {

/// One cell of the grid: one level of every axis, and the run config they resolve to.
struct StudyCell {
  /// "<level>__<level>..." in axis order ("base" for a study without axes); the folder runs/<name>/.
  std::string name;
  /// The level name of each axis, in axis order.
  std::vector<std::string> levels;
  /// The resolved config with the study's first seed (each run sets its own trainer.seed).
  RunConfig config;
};

/// One run of the study: a cell with one seed.
struct StudyRun {
  /// Index into StudyPlan::cells.
  int cell = 0;
  /// Its trainer.seed.
  long long seed = 0;
  /// Its folder relative to the study folder: runs/<cell>/seed<seed>.
  std::filesystem::path folder;
};

/// Where planStudy finds presets.
struct StudyPlanOptions {
  /// The preset folder (<resources>/configs); empty: no presets, whatever the study says.
  std::filesystem::path presetDir;
  /// When false the cells' configs are resolved but their envs and learners are not built once
  /// to check them (faster, for listing only).
  bool buildCheck = true;
};

/// The expanded study: its file, its cells in grid order (last axis fastest) and its runs
/// (cell-major, seeds in file order).
struct StudyPlan {
  /// The study file as read.
  StudyFile file;
  /// The cells.
  std::vector<StudyCell> cells;
  /// The runs.
  std::vector<StudyRun> runs;

  /// The config of one run: its cell's config with trainer.seed set to the run's seed.
  RunConfig runConfig(const StudyRun& run) const;
};

/// How many of the study's seeds a cell runs: all, or the smallest `seeds` of its levels.
std::size_t cellSeedCount(const StudyFile& file, const StudyCell& cell);

/// Expands and validates a study: for every cell, resolves defaults → preset → base_config →
/// the levels' config files → base → the levels' scene/algorithm/set (InputError at the override's file, line and key
/// for an unknown key, a bad value, an unknown scene or algorithm or a scene the algorithm cannot act in), then builds
/// its env and learners once so that nothing a run would refuse is left to be found later.
/// Scenes and algorithms are looked up in `catalog`.
StudyPlan planStudy(const Catalog& catalog, const StudyFile& file, const StudyPlanOptions& options);

}  // namespace dojo::core
