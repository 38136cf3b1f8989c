#pragma once
// Playing a model file in its scene: the config it plays in and a Session::play of fresh
// ModelPolicy copies — what the studio's File ▸ Open model… then Play runs.

#include <filesystem>
#include <memory>

#include "core/train/model_policy.h"
#include "core/train/session.h"

namespace dojo::core {

/// The config a model plays in: `opened.config` with the evaluation's scene parameters
/// (trainer.eval_set applied, then cleared) and one copy of the scene, so what is watched is
/// what `robodojo eval --model` measures.
RunConfig modelPlayConfig(const OpenedModel& opened);

/// A paused-until-started play session of `model` in `config`'s scene (see Session::play): one
/// fresh ModelPolicy per behaviour, deterministic actions, nothing learned or written but replays
/// in `recordDir` once recording is turned on. Throws InputError when the behaviours differ.
std::unique_ptr<Session> playModel(const Catalog& catalog, const PolicyModel& model, const RunConfig& config,
                                   const std::filesystem::path& recordDir = {});

}  // namespace dojo::core
