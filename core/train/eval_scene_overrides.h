#pragma once
// trainer.eval_set: scene parameters the periodic evaluation (and `robodojo eval`) uses instead of
// the training ones, e.g. "object_split=validation" so a grasping run is validated on held-out
// objects. One String key of the trainer section, so files, --set, the GUI and errors come from
// its ParamSpec like every other tunable.

#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// One `key=value` pair of trainer.eval_set; the key is a scene parameter (bare, or scene.x /
/// scene.params.x), the value YAML text for its type.
struct EvalSceneOverride {
  std::string key;
  std::string value;
};

/// Splits trainer.eval_set text: `key=value` pairs separated by ';' (so list values keep their
/// commas), blanks around each part ignored; empty text gives no pairs. Throws InputError at `where`
/// for a pair without '=' or without key.
std::vector<EvalSceneOverride> parseEvalSceneOverrides(const std::string& text, const InputLocation& where);

/// Checks every pair of config's trainer.eval_set against the scene's ParamSpecs (unknown keys with
/// "did you mean", wrong types, out of range); the error is at `where`, its key followed by
/// ": <scene key>" ("trainer.eval_set: object_split").
void validateEvalSceneOverrides(const RunConfig& config, const InputLocation& where);

/// `config` with trainer.eval_set applied to its scene section (unchanged when it is empty).
RunConfig withEvalSceneOverrides(const RunConfig& config);

}  // namespace dojo::core
