// planStudy: the grid's cells, each resolved through the same resolver as `robodojo train`, with
// every error pointed back at the line of the study (or config) file that caused it.
#include "core/train/study_plan.h"

#include "core/rl/common/algorithm.h"
#include "core/train/run_env.h"

namespace dojo::core {
namespace {

// Overrides are tagged with their index so the resolver's errors can be traced back to the file.
const std::string kTag = "\x01study-override#";

// An InputError of the resolver, moved to the study file line that caused it.
InputError relocated(const InputError& e, const std::vector<StudyOverride>& overrides, const std::string& studyFile,
                     const std::string& cell) {
  const std::string& key = e.where().key;
  if (e.where().file.empty() && key.rfind(kTag, 0) == 0) {
    const std::size_t index = std::stoul(key.substr(kTag.size()));
    return InputError(overrides.at(index).where, e.message());
  }
  if (e.where().file.empty())
    return InputError({studyFile, 0, 0, "cell " + cell + (key.empty() ? "" : " " + key)}, e.message());
  return e;
}

// True for keys that would set trainer.seed, which the study's `seeds` owns.
bool setsSeed(const std::string& key) { return key == "seed" || key == "trainer.seed"; }

StudyCell resolveCell(const Catalog& catalog, const StudyFile& file, const StudyPlanOptions& options,
                      const std::vector<int>& choice) {
  // The cell's name and overrides, later layers winning: base_config, the levels' config files,
  // the inline base, then the levels' own settings (axes in order within each layer).
  StudyCell cell;
  std::vector<const StudyLevel*> levels;
  for (std::size_t a = 0; a < file.axes.size(); ++a) {
    levels.push_back(&file.axes[a].levels[static_cast<std::size_t>(choice[a])]);
    cell.levels.push_back(levels.back()->name);
    cell.name += (cell.name.empty() ? "" : "__") + levels.back()->name;
  }
  std::vector<StudyOverride> located = file.baseConfig;
  for (const StudyLevel* level : levels)
    located.insert(located.end(), level->configOverrides.begin(), level->configOverrides.end());
  located.insert(located.end(), file.base.begin(), file.base.end());
  for (const StudyLevel* level : levels)
    located.insert(located.end(), level->overrides.begin(), level->overrides.end());
  if (cell.name.empty()) cell.name = "base";
  const std::string studyFile = file.path.string();

  // Resolve them like `train --set ...`, each tagged so its errors name its own line.
  RunConfigSources sources;
  if (file.usePresets) sources.presetDir = options.presetDir;
  for (std::size_t i = 0; i < located.size(); ++i) {
    // A config file's seed is simply replaced; the study file itself must not set one.
    if (setsSeed(located[i].key) && located[i].where.file == studyFile)
      throw InputError(located[i].where, "trainer.seed is set per run from the study's `seeds`; remove this key");
    sources.overrides.push_back({located[i].key, located[i].value, kTag + std::to_string(i)});
  }
  RunConfig first;
  try {
    first = resolveRunConfig(catalog, sources);
  } catch (const InputError& e) {
    throw relocated(e, located, studyFile, cell.name);
  }

  // Resolve the result once more from its own text, so the scene is probed with the cell's scene
  // parameters (overrides are applied after the probe of the first pass).
  const std::string textName = studyFile + " (cell " + cell.name + ")";
  try {
    RunConfigSources again;
    again.text = first.toYaml();
    again.textName = textName;
    cell.config = resolveRunConfig(catalog, again);
    cell.config.trainer.setFromText("seed", std::to_string(file.seeds.front()));
  } catch (const InputError& e) {
    if (!e.where().file.empty() && e.where().file != textName) throw;
    throw InputError({studyFile, 0, 0, "cell " + cell.name + (e.where().key.empty() ? "" : " " + e.where().key)},
                     e.message());
  }

  // Build the env and learners once: whatever a run would refuse is refused now.
  if (options.buildCheck) {
    try {
      const auto env = makeRunEnv(catalog, cell.config);
      const rl::AlgorithmEntry& algorithm = catalog.algorithm(cell.config.algorithmId);
      for (int b = 0; b < env->numBehaviours(); ++b) algorithm.create(cell.config.algorithm, env->behaviour(b), 0);
    } catch (const InputError& e) {
      if (!e.where().file.empty()) throw;
      throw InputError({studyFile, 0, 0, "cell " + cell.name + (e.where().key.empty() ? "" : " " + e.where().key)},
                       e.message());
    }
  }
  return cell;
}

}  // namespace

std::size_t cellSeedCount(const StudyFile& file, const StudyCell& cell) {
  std::size_t count = file.seeds.size();
  for (std::size_t a = 0; a < file.axes.size() && a < cell.levels.size(); ++a)
    for (const StudyLevel& level : file.axes[a].levels)
      if (level.name == cell.levels[a] && level.seedCount > 0)
        count = std::min(count, static_cast<std::size_t>(level.seedCount));
  return count;
}

RunConfig StudyPlan::runConfig(const StudyRun& run) const {
  RunConfig config = cells.at(static_cast<std::size_t>(run.cell)).config;
  config.trainer.setFromText("seed", std::to_string(run.seed));
  return config;
}

StudyPlan planStudy(const Catalog& catalog, const StudyFile& file, const StudyPlanOptions& options) {
  StudyPlan plan;
  plan.file = file;

  // Every combination of levels, the last axis changing fastest.
  std::vector<int> choice(file.axes.size(), 0);
  for (bool more = true; more;) {
    plan.cells.push_back(resolveCell(catalog, file, options, choice));
    more = false;
    for (std::size_t a = file.axes.size(); a-- > 0;) {
      if (++choice[a] < static_cast<int>(file.axes[a].levels.size())) {
        more = true;
        break;
      }
      choice[a] = 0;
    }
  }

  // Each cell once per seed, or per its first `seeds` seeds when one of its levels says so.
  for (std::size_t c = 0; c < plan.cells.size(); ++c) {
    const std::size_t count = std::min(file.seeds.size(), cellSeedCount(file, plan.cells[c]));
    for (std::size_t k = 0; k < count; ++k) {
      const long long seed = file.seeds[k];
      plan.runs.push_back({static_cast<int>(c), seed,
                           std::filesystem::path("runs") / plan.cells[c].name / ("seed" + std::to_string(seed))});
    }
  }
  return plan;
}

}  // namespace dojo::core
