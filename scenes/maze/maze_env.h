#pragma once
// Maze: a robot in a partially observable grid maze, after the maze experiment of Belton,
// "Autonomous Artificial Intelligence for Robotics Applications: The Limits of Classical Conditioning".

#include <array>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"
#include "core/params/param_binding.h"
#include "scenes/maze/maze_layout.h"

namespace dojo::scenes {

/// Which part of the task battery the env runs.
enum class MazeTask {
  Battery,  ///< task 1, then 2, then 3, each for steps_per_task steps, then task 3 for good
  Task1,    ///< fixed start → fixed goal
  Task2,    ///< fixed start → a goal drawn among all goals after every reach
  Task3     ///< a start drawn among all starts after every reach → the first goal
};

/// The maze scene's parameters; the defaults are the original experiment's.
struct MazeConfig {
  /// Path of a maze file (resources/mazes/README.md); empty for the built-in tuning maze.
  std::string mazeFile;
  /// Frames of the 8-cell neighbourhood stacked into one observation (the paper's k), in [1, 256].
  int frameStack = 8;
  /// Env steps each task of the battery lasts, in [1, 1e9].
  int stepsPerTask = 100000;
  /// The task or the battery of tasks.
  MazeTask task = MazeTask::Battery;
  /// Steps after which the env pipeline truncates an episode (episodic learners), in [0, 1e9]; a
  /// truncation leaves the robot where it is.
  int maxEpisodeSteps = 100000;
  /// Whether a goal reach is a terminal state (true) or, as in the original code, one step of a
  /// continuing stream: the step is then reported as truncated, the robot is back at a start at
  /// once and the step's observation is the start's, so learners bootstrap through the teleport.
  bool goalTerminal = true;

  template <class Binder>
  void describe(Binder& b) {
    using core::ApplyWhen;
    b.field(mazeFile, {.key = "maze_file",
                       .label = "Maze file",
                       .help = "Path of a maze text file (# wall, . free, S/s starts, G/g goals); empty for the "
                               "built-in tuning maze.",
                       .group = "Maze",
                       .when = ApplyWhen::Restart});
    b.field(frameStack, {.key = "frame_stack",
                         .label = "Stacked frames",
                         .help = "Number of past 8-cell wall readings in one observation (newest first).",
                         .min = 1,
                         .max = 256,
                         .unit = "frames",
                         .group = "Sensing",
                         .when = ApplyWhen::Restart});
    b.field(stepsPerTask, {.key = "steps_per_task",
                           .label = "Steps per task",
                           .help = "Env steps each task of the battery lasts before the next one starts.",
                           .min = 1,
                           .max = 1e9,
                           .unit = "steps",
                           .group = "Task",
                           .when = ApplyWhen::Restart});
    b.enumField(
        task,
        {.key = "task",
         .label = "Task",
         .help = "battery runs tasks 1, 2, 3 in turn; 1: fixed start and goal; 2: goal drawn among "
                 "the goals after every reach; 3: start drawn among the starts, first goal.",
         .group = "Task",
         .when = ApplyWhen::Restart},
        {{"battery", MazeTask::Battery}, {"1", MazeTask::Task1}, {"2", MazeTask::Task2}, {"3", MazeTask::Task3}});
    b.field(maxEpisodeSteps, {.key = "max_episode_steps",
                              .label = "Episode limit",
                              .help = "Steps after which an episode is truncated for episodic learners (the robot "
                                      "stays where it is); 0: no limit.",
                              .min = 0,
                              .max = 1e9,
                              .unit = "steps",
                              .group = "Task",
                              .when = ApplyWhen::NextEpisode});
    b.field(goalTerminal, {.key = "goal_terminal",
                           .label = "Goal is terminal",
                           .help = "true: a goal reach ends the episode in a terminal state; false: it is "
                                   "reported as a truncation whose observation is the start's (the original "
                                   "code's continuing stream, learners bootstrap through the teleport).",
                           .group = "Task",
                           .when = ApplyWhen::Restart});
  }
};

/// The robot senses whether each of its 8 neighbours is a wall and moves up, down, left or right;
/// moving into a wall leaves it in place. Reaching the goal pays 1 and ends the episode, and the
/// next reset() puts the robot back at a start: one continuing lifetime whose episodes are the
/// segments between goal reaches. The env counts its steps and switches tasks itself.
///
/// Observation: Box of 8·frame_stack values in {0, 1} (1 = wall; cells outside the grid are walls),
/// frame 0 (the current reading) first, then older ones. Within a frame the neighbours are in
/// reading order: 0 up-left, 1 up, 2 up-right, 3 left, 4 right, 5 down-left, 6 down, 7 down-right.
/// Action: Discrete(4): 0 up, 1 down, 2 left, 3 right, so action a is blocked exactly when
/// observation element kBlockedIndex[a] is 1.
///
/// Reward terms: goal_task1..3 (1 on a goal reach during that task, weight 1) and steps_to_goal
/// (on a reach: the steps since the previous reach, weight 0), so metrics.csv's per-episode term
/// sums give the goal reaches per task and the steps of every reach.
class MazeEnv final : public core::Env {
 public:
  /// Observation element that is 1 when action a (0 up, 1 down, 2 left, 3 right) walks into a wall.
  static constexpr int kBlockedIndex[4] = {1, 6, 3, 4};
  /// Values per frame.
  static constexpr int kFrameSize = 8;

  /// Loads the maze (file or built-in); a bad file throws core::InputError with line and column.
  explicit MazeEnv(const MazeConfig& config = {});
  /// Uses an already parsed maze (tests, the studio's editor).
  MazeEnv(const MazeConfig& config, MazeLayout maze);

  const core::Space& observationSpace() const override { return m_observationSpace; }
  const core::Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<core::RewardTermSpec>& rewardTerms() const override { return m_rewardTerms; }
  bool definesSuccess() const override { return true; }

  /// With a seed: a new lifetime (step count 0, task 1, the first start, the frame stack filled with
  /// the first reading). Without one: after a goal reach places the robot at the task's next start,
  /// otherwise (after a truncation) leaves it where it is.
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  /// Moves (or bumps into a wall), then checks the goal and advances the task clock.
  void step(const Eigen::VectorXf& action, core::StepResult& out) override;

  std::string snapshot() const override;
  void restore(const std::string& snapshot) override;

  /// Floor, wall boxes, start and goal markers, the current-goal beacon and the robot (1 m cells, z up).
  core::RenderDescription renderDescription() const override;
  void poses(core::PoseSnapshot& out) const override;

  /// The maze.
  const MazeLayout& maze() const { return m_maze; }
  /// The robot's cell.
  MazeCell robot() const { return m_robot; }
  /// The goal cell currently rewarded.
  MazeCell goal() const { return m_maze.goals[static_cast<std::size_t>(m_goalIndex)]; }
  /// The current task, 1..3.
  int currentTask() const;
  /// Steps since the lifetime began (the last seeded reset).
  long long lifetimeSteps() const { return m_lifetimeSteps; }
  /// Goal reaches so far in task t (1..3) of this lifetime.
  long long goalReaches(int task) const { return m_reaches[static_cast<std::size_t>(task - 1)]; }
  /// Puts the robot on a free cell (tests, the studio's drag); the newest frame becomes its reading,
  /// older frames stay.
  void placeRobot(MazeCell cell);
  /// The parameters in use.
  const MazeConfig& config() const { return m_config; }

 private:
  void beginLifetime();
  void enterTask(int task);
  void placeAtStart();
  void readNeighbourhood(float* frame) const;
  void writeObservation(Eigen::VectorXf& observation) const;

  MazeConfig m_config;
  MazeLayout m_maze;
  core::Space m_observationSpace;
  core::Space m_actionSpace;
  std::vector<core::RewardTermSpec> m_rewardTerms;

  core::Rng m_rng;
  MazeCell m_robot;
  int m_goalIndex = 0;
  int m_task = 1;
  long long m_lifetimeSteps = 0;
  long long m_stepsSinceReach = 0;
  std::array<long long, 3> m_reaches{};
  bool m_placementDue = false;  // the last step reached the goal; reset() moves the robot to a start
  bool m_started = false;       // a lifetime has begun
  Eigen::VectorXf m_frames;     // frame_stack frames, ring buffer of kFrameSize values each
  int m_newestFrame = 0;
};

/// Adds `maze` to the scene registry.
void registerMaze(core::SceneRegistry& registry);

}  // namespace dojo::scenes
