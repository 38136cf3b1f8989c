#include "core/train/eval_scene_overrides.h"

#include <algorithm>

namespace dojo::core {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// The scene key of a pair: "scene.params.x" and "scene.x" name the same parameter as "x".
std::string sceneKey(const std::string& key) {
  for (const char* prefix : {"scene.params.", "scene."})
    if (key.rfind(prefix, 0) == 0) return key.substr(std::string(prefix).size());
  return key;
}

// Applies every pair to `scene`; errors carry the location with the offending key.
void applyPairs(ParamSet& scene, const std::string& text, const InputLocation& where) {
  for (const EvalSceneOverride& pair : parseEvalSceneOverrides(text, where)) {
    InputLocation at = where;
    at.key = (where.key.empty() ? std::string("trainer.eval_set") : where.key) + ": " + pair.key;
    scene.setFromText(sceneKey(pair.key), pair.value, at);
  }
}

}  // namespace

std::vector<EvalSceneOverride> parseEvalSceneOverrides(const std::string& text, const InputLocation& where) {
  // Split at ';', skip empty parts, split each at its first '='.
  std::vector<EvalSceneOverride> pairs;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string part = trimmed(text.substr(start, end - start));
    start = end + 1;
    if (part.empty()) continue;
    const auto eq = part.find('=');
    const std::string key = eq == std::string::npos ? std::string() : trimmed(part.substr(0, eq));
    if (key.empty()) {
      throw InputError(
          where,
          "expected scene key=value pairs separated by ';', such as object_split=validation; got '" + part + "'");
    }
    pairs.push_back({key, trimmed(part.substr(eq + 1))});
  }
  return pairs;
}

void validateEvalSceneOverrides(const RunConfig& config, const InputLocation& where) {
  // Apply to a copy: every error the real application could raise is raised here, before the run.
  ParamSet scene = config.scene;
  applyPairs(scene, config.trainerConfig().evalSet, where);
}

RunConfig withEvalSceneOverrides(const RunConfig& config) {
  RunConfig evaluated = config;
  applyPairs(evaluated.scene, config.trainerConfig().evalSet, {"", 0, 0, "trainer.eval_set"});
  return evaluated;
}

}  // namespace dojo::core
