#pragma once
// The run config a checkpoint stores, resolved for resuming, forking and evaluating it.

#include <filesystem>

#include "core/train/checkpoint.h"
#include "core/train/run_config.h"

namespace dojo::core {

/// Resolves the config stored in `data` (read from `checkpointPath`; errors name it). When the
/// checkpoint lies in a run folder's checkpoints/ and that run kept its scene file as scene.yaml,
/// the copy replaces the scene file the config names, so later edits or removal of the original
/// cannot change what the checkpoint continues. Ids are looked up in `catalog`.
RunConfig resolveStoredConfig(const Catalog& catalog, const CheckpointData& data,
                              const std::filesystem::path& checkpointPath);

}  // namespace dojo::core
