#include "scenes/maze/maze_run_value_map.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/base/input_error.h"
#include "core/env/vec_normalize.h"
#include "scenes/maze/maze_env.h"

namespace dojo::scenes {

MazeRunValueMap computeRunValueMap(const core::RestoredRun& run, const std::string& source,
                                   const MazeValueMapOptions& options) {
  // The maze the run was trained on: the scene rebuilt from the stored scene params.
  if (run.config.sceneId != "maze")
    throw core::InputError({source, 0, 0, "scene"},
                           "heatmap needs a maze run, this one is '" + run.config.sceneId + "'");
  // The maze folder registers its own entry into a local registry, so no catalog is needed.
  core::SceneRegistry mazeOnly;
  registerMaze(mazeOnly);
  const auto sceneEnv = mazeOnly.find("maze", {}, "scene").create(run.config.scene);
  const auto* mazeEnv = dynamic_cast<const MazeEnv*>(sceneEnv.get());
  if (!mazeEnv) throw std::logic_error("the maze scene did not create a MazeEnv");

  // Observations reach the learner as in training: normalized when the run normalized them.
  core::VecNormalize* normalizer = core::findNormalizer(*run.env);
  const core::NormalizerStatistics stats = normalizer ? normalizer->statistics(0) : core::NormalizerStatistics{};
  Eigen::MatrixXf normalized;
  rl::Algorithm& learner = *run.learners.front();
  const MazeValueEstimator estimate = [&](const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
    if (!stats.normalizeObservation) return learner.estimateValues(observations, values);
    const Eigen::ArrayXf mean = stats.obsMean.cast<float>().array();
    const Eigen::ArrayXf scale = (stats.obsVar.array() + stats.epsilon).sqrt().cast<float>();
    const auto clip = static_cast<float>(stats.clipObs);
    normalized = ((observations.array().colwise() - mean).colwise() / scale).cwiseMax(-clip).cwiseMin(clip).matrix();
    return learner.estimateValues(normalized, values);
  };

  // The map over random visits of every free cell.
  auto map = computeMazeValueMap(mazeEnv->maze(), mazeEnv->config().frameStack, estimate, options);
  if (!map)
    throw core::InputError({source, 0, 0, "algorithm"}, "the " + run.config.algorithmId +
                                                            " learner has no value estimate (value maps need dqn, "
                                                            "a2c or ase_ace)");
  return {mazeEnv->maze(), std::move(*map)};
}

std::string mazeValueMapCsv(const MazeLayout& maze, const MazeValueMap& map) {
  // A header, then one row per cell in reading order; walls have an empty value.
  std::ostringstream csv;
  csv << "row,col,cell,value\n";
  std::istringstream lines(maze.toText());
  std::string line;
  for (int row = 0; row < maze.height && std::getline(lines, line); ++row) {
    for (int col = 0; col < maze.width; ++col) {
      const double value = map.at(row, col);
      csv << row << ',' << col << ',' << line[static_cast<std::size_t>(col)] << ',';
      if (std::isfinite(value)) {
        char number[32];
        std::snprintf(number, sizeof number, "%.9g", value);
        csv << number;
      }
      csv << '\n';
    }
  }
  return csv.str();
}

}  // namespace dojo::scenes
