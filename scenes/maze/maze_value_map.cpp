#include "scenes/maze/maze_value_map.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenes/maze/maze_env.h"

namespace dojo::scenes {
namespace {

// The 8 neighbours in MazeEnv's reading order (row, column offsets).
constexpr int kNeighbourOffsets[MazeEnv::kFrameSize][2] = {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1},
                                                           {0, 1},   {1, -1}, {1, 0},  {1, 1}};
// The 4 move directions: up, down, left, right.
constexpr int kDirections[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};

}  // namespace

std::vector<MazeCell> randomMazeHistory(const MazeLayout& maze, MazeCell cell, int frameStack, core::Rng& rng) {
  // Walk back in time from the cell: a free neighbour is where the robot came from, a wall means it
  // bumped into it and stayed.
  std::vector<MazeCell> history(static_cast<std::size_t>(frameStack));
  history[0] = cell;
  for (int j = 1; j < frameStack; ++j) {
    const MazeCell here = history[static_cast<std::size_t>(j - 1)];
    const int d = static_cast<int>(rng.integer(4));
    const MazeCell from{here.row + kDirections[d][0], here.col + kDirections[d][1]};
    history[static_cast<std::size_t>(j)] = maze.isWall(from.row, from.col) ? here : from;
  }
  return history;
}

void mazeObservationOf(const MazeLayout& maze, const std::vector<MazeCell>& history, float* observation) {
  // One 8-cell wall reading per remembered position, newest first.
  for (std::size_t j = 0; j < history.size(); ++j)
    for (int n = 0; n < MazeEnv::kFrameSize; ++n)
      observation[j * MazeEnv::kFrameSize + static_cast<std::size_t>(n)] =
          maze.isWall(history[j].row + kNeighbourOffsets[n][0], history[j].col + kNeighbourOffsets[n][1]) ? 1.0f : 0.0f;
}

std::optional<MazeValueMap> computeMazeValueMap(const MazeLayout& maze, int frameStack,
                                                const MazeValueEstimator& estimate,
                                                const MazeValueMapOptions& options) {
  MazeValueMap map{maze.height, maze.width,
                   std::vector<double>(static_cast<std::size_t>(maze.height * maze.width),
                                       std::numeric_limits<double>::quiet_NaN())};
  core::Rng rng(options.seed);
  Eigen::MatrixXf observations(MazeEnv::kFrameSize * frameStack, options.visits);
  Eigen::VectorXf values;

  // Every free cell in reading order: a batch of random histories, scored at once, averaged.
  for (int row = 0; row < maze.height; ++row) {
    for (int col = 0; col < maze.width; ++col) {
      if (maze.isWall(row, col)) continue;
      for (int v = 0; v < options.visits; ++v)
        mazeObservationOf(maze, randomMazeHistory(maze, {row, col}, frameStack, rng), observations.col(v).data());
      if (!estimate(observations, values)) return std::nullopt;
      if (values.size() != options.visits)
        throw std::logic_error("a value estimator returned the wrong number of values");
      map.values[static_cast<std::size_t>(row * maze.width + col)] = values.cast<double>().mean();
    }
  }
  return map;
}

}  // namespace dojo::scenes
