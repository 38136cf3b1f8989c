// The maze-navigating robot of Belton, "Autonomous Artificial Intelligence for Robotics
// Applications: The Limits of Classical Conditioning" (section 5, Figures 13-15).
//
// 1. Grid world; the robot occupies one free cell and moves up, down, left or right. A move into
//    a wall (or off the grid) leaves it in place.
// 2. Sensing: whether each of the 8 surrounding cells is a wall, stacked over the last k steps
//    (frame 0 newest). A seeded reset fills the stack with the first reading.
// 3. Reward 1 on entering the goal cell; the step is terminal and the next reset() puts the robot
//    back at a start, so one lifetime is a continuing task whose episodes are the segments between
//    reaches. A truncation by the pipeline's time limit leaves the robot in place.
//    With goal_terminal false the reach step is instead reported as truncated, the robot is put
//    back at a start within the step and the step's observation is the start's reading, so a
//    learner bootstraps from the start state (the original code's unbroken stream).
// 4. The env counts its steps. Battery: task 1 (start S → goal G), task 2 (start S → a goal drawn
//    uniformly among all goals after every reach), task 3 (a start drawn uniformly among all starts
//    after every reach → goal G), steps_per_task steps each; task 3 continues after that. When the
//    task changes the robot stays where it is and the new task's goal applies at once.
// 5. The reward is split into one term per task (so per-task reaches are logged) plus a zero-weight
//    steps_to_goal term carrying each reach's step count.
#include "scenes/maze/maze_env.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/base/binary_io.h"
#include "core/base/input_error.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
constexpr std::uint32_t kSnapshotVersion = 1;

// Neighbour offsets (row, column) in the observation's reading order.
constexpr int kNeighbours[MazeEnv::kFrameSize][2] = {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1},
                                                     {0, 1},   {1, -1}, {1, 0},  {1, 1}};
// Moves of actions 0 up, 1 down, 2 left, 3 right.
constexpr int kMoves[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};

// Drawing sizes in metres: 1 m cells, x along columns, y up the page.
constexpr float kWallHeight = 0.6f;
constexpr float kMarkerHeight = 0.02f;
constexpr float kRobotRadius = 0.3f;

MazeLayout loadConfiguredMaze(const MazeConfig& config) {
  if (config.mazeFile.empty()) return parseMaze(defaultMazeText(), "built-in tuning maze");
  return loadMazeFile(config.mazeFile);
}

}  // namespace

MazeEnv::MazeEnv(const MazeConfig& config) : MazeEnv(config, loadConfiguredMaze(config)) {}

MazeEnv::MazeEnv(const MazeConfig& config, MazeLayout maze) : m_config(config), m_maze(std::move(maze)) {
  if (m_config.frameStack < 1) throw core::InputError({.key = "frame_stack"}, "must be at least 1");
  if (m_config.stepsPerTask < 1) throw core::InputError({.key = "steps_per_task"}, "must be at least 1");
  const int size = kFrameSize * m_config.frameStack;
  m_observationSpace = core::Space::box(Eigen::VectorXf::Zero(size), Eigen::VectorXf::Ones(size));
  m_actionSpace = core::Space::discrete(4);
  m_rewardTerms = {
      {.key = "goal_task1",
       .label = "Goal (task 1)",
       .help = "1 when the robot reaches the goal during task 1 (fixed start and goal).",
       .defaultWeight = 1.0},
      {.key = "goal_task2",
       .label = "Goal (task 2)",
       .help = "1 when the robot reaches the goal during task 2 (moving goal).",
       .defaultWeight = 1.0},
      {.key = "goal_task3",
       .label = "Goal (task 3)",
       .help = "1 when the robot reaches the goal during task 3 (moving start).",
       .defaultWeight = 1.0},
      {.key = "steps_to_goal",
       .label = "Steps to goal",
       .help = "On a goal reach, the steps taken since the previous reach (or the lifetime's start); 0 otherwise.",
       .defaultWeight = 0.0}};
  m_rewardWeights = Eigen::VectorXd(4);
  m_rewardWeights << 1.0, 1.0, 1.0, 0.0;
  m_frames = Eigen::VectorXf::Zero(size);
  m_robot = m_maze.starts.front();
}

int MazeEnv::currentTask() const { return m_task; }

void MazeEnv::beginLifetime() {
  // A fresh lifetime starts task 1 of the battery (or the chosen task) at the first start.
  m_lifetimeSteps = 0;
  m_stepsSinceReach = 0;
  m_reaches = {};
  m_placementDue = false;
  m_started = true;
  m_task = 0;
  enterTask(m_config.task == MazeTask::Battery ? 1 : static_cast<int>(m_config.task));
  m_robot = m_maze.starts.front();
  if (m_task == 3) placeAtStart();
  // The whole stack holds the first reading.
  m_newestFrame = 0;
  for (int f = 0; f < m_config.frameStack; ++f) readNeighbourhood(m_frames.data() + f * kFrameSize);
}

void MazeEnv::enterTask(int task) {
  // The goal rule of the new task applies at once; the robot stays where it is.
  m_task = task;
  if (task == 2)
    m_goalIndex = static_cast<int>(m_rng.integer(m_maze.goals.size()));
  else
    m_goalIndex = 0;
}

void MazeEnv::placeAtStart() {
  // Task 3 draws a start, task 2 draws the next goal, task 1 changes nothing but the position.
  if (m_task == 3)
    m_robot = m_maze.starts[static_cast<std::size_t>(m_rng.integer(m_maze.starts.size()))];
  else
    m_robot = m_maze.starts.front();
  if (m_task == 2) m_goalIndex = static_cast<int>(m_rng.integer(m_maze.goals.size()));
}

void MazeEnv::readNeighbourhood(float* frame) const {
  for (int n = 0; n < kFrameSize; ++n)
    frame[n] = m_maze.isWall(m_robot.row + kNeighbours[n][0], m_robot.col + kNeighbours[n][1]) ? 1.0f : 0.0f;
}

void MazeEnv::writeObservation(Eigen::VectorXf& observation) const {
  // Newest frame first, then back in time through the ring.
  const int k = m_config.frameStack;
  observation.resize(kFrameSize * k);
  for (int j = 0; j < k; ++j) {
    const int slot = (m_newestFrame - j + k) % k;
    observation.segment<kFrameSize>(j * kFrameSize) = m_frames.segment<kFrameSize>(slot * kFrameSize);
  }
}

void MazeEnv::placeRobot(MazeCell cell) {
  if (m_maze.isWall(cell.row, cell.col))
    throw core::InputError({.key = "robot"}, "the robot must stand on a free cell");
  m_robot = cell;
  readNeighbourhood(m_frames.data() + m_newestFrame * kFrameSize);
}

void MazeEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  if (seed) m_rng.reseed(*seed);
  if (seed || !m_started) {
    beginLifetime();
  } else if (m_placementDue) {
    // After a goal reach: back to a start, with the new reading pushed onto the stack.
    m_placementDue = false;
    placeAtStart();
    m_newestFrame = (m_newestFrame + 1) % m_config.frameStack;
    readNeighbourhood(m_frames.data() + m_newestFrame * kFrameSize);
  }
  writeObservation(observation);
}

void MazeEnv::step(const Eigen::VectorXf& action, core::StepResult& out) {
  // Move unless the target cell is a wall.
  const float raw = std::isfinite(action[0]) ? action[0] : 0.0f;
  const int a = std::clamp(static_cast<int>(std::lround(std::clamp(raw, 0.0f, 3.0f))), 0, 3);
  const MazeCell target{m_robot.row + kMoves[a][0], m_robot.col + kMoves[a][1]};
  if (!m_maze.isWall(target.row, target.col)) m_robot = target;
  ++m_lifetimeSteps;
  ++m_stepsSinceReach;

  // Goal check, credited to the task the step was taken in.
  out.rewardTerms.setZero(4);
  out.terminated = false;
  out.truncated = false;
  out.success = false;
  if (m_robot == goal()) {
    out.rewardTerms[m_task - 1] = 1.0;
    out.rewardTerms[3] = static_cast<double>(m_stepsSinceReach);
    ++m_reaches[static_cast<std::size_t>(m_task - 1)];
    m_stepsSinceReach = 0;
    out.success = true;
    if (m_config.goalTerminal) {
      m_placementDue = true;
      out.terminated = true;
    } else {
      // Continuing stream: back to a start now, so the reading below is the start's.
      placeAtStart();
      out.truncated = true;
    }
  }
  out.reward = weightedReward(out.rewardTerms);

  // Sense, then let the task clock move on.
  m_newestFrame = (m_newestFrame + 1) % m_config.frameStack;
  readNeighbourhood(m_frames.data() + m_newestFrame * kFrameSize);
  writeObservation(out.observation);
  if (m_config.task == MazeTask::Battery) {
    const int task = static_cast<int>(std::min<long long>(3, 1 + m_lifetimeSteps / m_config.stepsPerTask));
    if (task != m_task) enterTask(task);
  }
}

std::string MazeEnv::snapshot() const {
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  out.write<std::int32_t>(m_robot.row);
  out.write<std::int32_t>(m_robot.col);
  out.write<std::int32_t>(m_goalIndex);
  out.write<std::int32_t>(m_task);
  out.write<std::int64_t>(m_lifetimeSteps);
  out.write<std::int64_t>(m_stepsSinceReach);
  for (long long reaches : m_reaches) out.write<std::int64_t>(reaches);
  out.write<std::uint8_t>(m_placementDue ? 1 : 0);
  out.write<std::uint8_t>(m_started ? 1 : 0);
  out.write<std::int32_t>(m_newestFrame);
  out.writeMatrix(m_frames);
  core::writeRngState(out, m_rng);
  return out.bytes();
}

void MazeEnv::restore(const std::string& snapshot) {
  core::BinaryReader in(snapshot, "maze snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("maze snapshot version");
  MazeCell robot;
  robot.row = in.read<std::int32_t>();
  robot.col = in.read<std::int32_t>();
  const auto goalIndex = in.read<std::int32_t>();
  const auto task = in.read<std::int32_t>();
  const auto lifetimeSteps = in.read<std::int64_t>();
  const auto stepsSinceReach = in.read<std::int64_t>();
  std::array<long long, 3> reaches{};
  for (long long& r : reaches) r = in.read<std::int64_t>();
  const auto placementDue = in.read<std::uint8_t>();
  const auto started = in.read<std::uint8_t>();
  const auto newestFrame = in.read<std::int32_t>();
  const Eigen::VectorXf frames = in.readMatrix<Eigen::VectorXf>(m_frames.size(), 1);
  core::Rng rng;
  core::readRngState(in, rng);
  if (!in.atEnd()) in.corrupt("trailing bytes");
  // Everything must describe a state of this maze.
  if (m_maze.isWall(robot.row, robot.col)) in.corrupt("robot cell");
  if (goalIndex < 0 || goalIndex >= static_cast<int>(m_maze.goals.size())) in.corrupt("goal index");
  if (task < 1 || task > 3 || lifetimeSteps < 0 || stepsSinceReach < 0 || placementDue > 1 || started > 1)
    in.corrupt("maze counters");
  if (newestFrame < 0 || newestFrame >= m_config.frameStack) in.corrupt("frame index");
  if (!((frames.array() == 0.0f) || (frames.array() == 1.0f)).all()) in.corrupt("frames");
  m_robot = robot;
  m_goalIndex = goalIndex;
  m_task = task;
  m_lifetimeSteps = lifetimeSteps;
  m_stepsSinceReach = stepsSinceReach;
  m_reaches = reaches;
  m_placementDue = placementDue == 1;
  m_started = started == 1;
  m_newestFrame = newestFrame;
  m_frames = frames;
  m_rng = rng;
}

core::RenderDescription MazeEnv::renderDescription() const {
  using Shape = core::BodyVisual::Shape;
  core::RenderDescription description;
  const auto w = static_cast<float>(m_maze.width), h = static_cast<float>(m_maze.height);
  description.bodies.push_back({.name = "floor",
                                .shape = Shape::Plane,
                                .size = Eigen::Vector3f(w, h, 0.0f),
                                .color = Eigen::Vector4f(0.85f, 0.85f, 0.82f, 1.0f)});
  // One box per wall cell, in reading order.
  for (int r = 0; r < m_maze.height; ++r)
    for (int c = 0; c < m_maze.width; ++c)
      if (m_maze.isWall(r, c))
        description.bodies.push_back({.name = "wall_" + std::to_string(r) + "_" + std::to_string(c),
                                      .shape = Shape::Box,
                                      .size = Eigen::Vector3f(1.0f, 1.0f, kWallHeight),
                                      .color = Eigen::Vector4f(0.35f, 0.3f, 0.3f, 1.0f)});
  for (std::size_t i = 0; i < m_maze.starts.size(); ++i)
    description.bodies.push_back({.name = "start_" + std::to_string(i + 1),
                                  .shape = Shape::Box,
                                  .size = Eigen::Vector3f(0.9f, 0.9f, kMarkerHeight),
                                  .color = Eigen::Vector4f(0.2f, 0.7f, 0.3f, 1.0f)});
  for (std::size_t i = 0; i < m_maze.goals.size(); ++i)
    description.bodies.push_back({.name = "goal_" + std::to_string(i + 1),
                                  .shape = Shape::Box,
                                  .size = Eigen::Vector3f(0.9f, 0.9f, kMarkerHeight),
                                  .color = Eigen::Vector4f(0.9f, 0.75f, 0.2f, 1.0f)});
  description.bodies.push_back({.name = "current_goal",
                                .shape = Shape::Cylinder,
                                .size = Eigen::Vector3f(0.15f, 1.0f, 0.0f),
                                .color = Eigen::Vector4f(1.0f, 0.85f, 0.1f, 0.8f)});
  description.bodies.push_back({.name = "robot",
                                .shape = Shape::Sphere,
                                .size = Eigen::Vector3f(kRobotRadius, 0.0f, 0.0f),
                                .color = Eigen::Vector4f(0.2f, 0.4f, 0.85f, 1.0f)});
  description.cameraTarget = Eigen::Vector3f(0.5f * w, 0.5f * h, 0.0f);
  description.cameraDistance = 1.3f * std::max(w, h);
  return description;
}

void MazeEnv::poses(core::PoseSnapshot& out) const {
  // Cell (r, c) is centred at x = c + ½, y = height − r − ½, in the order of renderDescription().
  auto centre = [&](MazeCell cell, float z) {
    return Eigen::Vector3f(static_cast<float>(cell.col) + 0.5f, static_cast<float>(m_maze.height - cell.row) - 0.5f, z);
  };
  out.poses.clear();
  core::Pose pose;
  pose.position =
      Eigen::Vector3f(0.5f * static_cast<float>(m_maze.width), 0.5f * static_cast<float>(m_maze.height), 0.0f);
  out.poses.push_back(pose);
  for (int r = 0; r < m_maze.height; ++r)
    for (int c = 0; c < m_maze.width; ++c)
      if (m_maze.isWall(r, c)) {
        pose.position = centre({r, c}, 0.5f * kWallHeight);
        out.poses.push_back(pose);
      }
  for (const MazeCell& cell : m_maze.starts) {
    pose.position = centre(cell, 0.5f * kMarkerHeight);
    out.poses.push_back(pose);
  }
  for (const MazeCell& cell : m_maze.goals) {
    pose.position = centre(cell, 0.5f * kMarkerHeight);
    out.poses.push_back(pose);
  }
  pose.position = centre(goal(), 0.5f);
  out.poses.push_back(pose);
  pose.position = centre(m_robot, kRobotRadius);
  out.poses.push_back(pose);
}

void registerMaze(core::SceneRegistry& registry) {
  registry.add({.id = "maze",
                .displayName = "Maze robot",
                .description = "A robot that senses only its 8 neighbouring cells must find the goal of a grid maze "
                               "through a battery of three tasks (fixed goal, moving goal, moving start); reproduces "
                               "the maze experiment of Belton's 'The Limits of Classical Conditioning'.",
                .paramSpecs = [] { return core::paramSpecsOf<MazeConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  return std::make_unique<MazeEnv>(core::configFrom<MazeConfig>(params));
                },
                .createBatch = {},
                .defaultAlgorithm = "dqn",
                .resetDependsOnSeed = false});
}

}  // namespace dojo::scenes
