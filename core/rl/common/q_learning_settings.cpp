#include "core/rl/common/q_learning_settings.h"

#include <string>

#include "core/rl/common/prioritized_replay_buffer.h"
#include "core/rl/common/schedules.h"

namespace dojo::rl {

bool QExplorationState::advance(const QLearningSettings& settings, const TrainingProgress& progress, int numAgents) {
  // ε follows the run's progress; the target network follows the env-step count.
  explorationRate =
      stepsOrFractionRamp(settings.explorationInitialEps, settings.explorationFinalEps, settings.explorationSteps,
                          settings.explorationFraction, progress.steps, progress.remaining());
  stepsSinceTargetUpdate += numAgents;
  if (stepsSinceTargetUpdate < settings.targetUpdateInterval) return false;
  stepsSinceTargetUpdate = 0;
  return true;
}

void QExplorationState::save(core::BinaryWriter& out) const {
  out.write<double>(explorationRate);
  out.write<std::int64_t>(stepsSinceTargetUpdate);
}

void QExplorationState::load(core::BinaryReader& in, const char* learner) {
  // Validate before taking the values, so a corrupt file leaves the state as it was.
  const double rate = in.read<double>();
  const auto steps = in.read<std::int64_t>();
  if (!(rate >= 0.0 && rate <= 1.0) || steps < 0) in.corrupt(std::string(learner) + " exploration state");
  explorationRate = rate;
  stepsSinceTargetUpdate = steps;
}

std::unique_ptr<ReplayBuffer> makeQReplayBuffer(const QLearningSettings& settings, const BehaviourInfo& behaviour,
                                                int actionSize) {
  const int observationSize = behaviour.observationSpace.flatSize();
  const ObservationStorage storage = observationStorageFor(behaviour.observationSpace);
  if (!settings.prioritizedReplay)
    return std::make_unique<ReplayBuffer>(settings.bufferSize, observationSize, actionSize, storage);
  PrioritizedReplayOptions options;
  options.alpha = settings.prioritizedReplayAlpha;
  options.beta0 = settings.prioritizedReplayBeta0;
  options.epsilon = settings.prioritizedReplayEps;
  return std::make_unique<PrioritizedReplayBuffer>(settings.bufferSize, observationSize, actionSize, options, storage);
}

}  // namespace dojo::rl
