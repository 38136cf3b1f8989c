#pragma once
// Model export: a run's deterministic policy as a self-contained JSON document that a small
// reader in any language can evaluate (format "robodojo-model", documented in core/train/README.md).

#include <string>

#include "core/env/space.h"
#include "core/train/policy_model.h"
#include "core/train/restored_run.h"

namespace dojo::core {

/// The JSON text of a restored run's policies: per behaviour its spaces, observation
/// normalization statistics, action rule and network (layers with their weights). Throws
/// InputError when a learner or a layer cannot be exported.
std::string exportModelJson(const RestoredRun& run);
/// The same document for a policy-only model (`where` names it in errors).
std::string modelJson(const PolicyModel& model, const std::string& where);
/// A space as the model formats store it: {"kind":"box","shape":…,"low":…,"high":…},
/// {"kind":"discrete","n":…} or {"kind":"multi_discrete","nvec":…}.
std::string modelSpaceJson(const Space& space);

}  // namespace dojo::core
