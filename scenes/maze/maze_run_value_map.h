#pragma once
// The value map of a trained maze run (shared by `robodojo heatmap` and the studio's maze editor).

#include <string>

#include "core/train/restored_run.h"
#include "scenes/maze/maze_value_map.h"

namespace dojo::scenes {

/// A run's maze and its learner's value map.
struct MazeRunValueMap {
  /// The maze the run was trained on (rebuilt from its stored scene params).
  MazeLayout maze;
  /// The mean value estimate per cell.
  MazeValueMap map;
};

/// Computes the value map of a restored maze run with its first learner, feeding observations
/// normalized as in training when the run normalized them. `source` names the run in errors.
/// Throws core::InputError when the run is not a maze run or its learner has no value estimate.
/// Declared here, implemented only from headers of core/train, so scenes need not link dojo_train.
MazeRunValueMap computeRunValueMap(const core::RestoredRun& run, const std::string& source,
                                   const MazeValueMapOptions& options = {});

/// The heatmap CSV: header `row,col,cell,value`, one row per cell in reading order, `cell` the
/// maze character, `value` empty on walls.
std::string mazeValueMapCsv(const MazeLayout& maze, const MazeValueMap& map);

}  // namespace dojo::scenes
