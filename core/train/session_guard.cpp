// Session guards: the divergence guard over the learners and the sim_unstable events of the env.
//
// 1. After every update that reports (a train.csv row), its statistics and then that learner's
//    parameter blocks are checked for NaN and infinities (firstNonFiniteStatistic, ...Parameter);
//    when nothing diverges the guard only reads, so results are unchanged.
// 2. Before any checkpoint (periodic, final, best) every learner's parameters are checked; a
//    non-finite one refuses the write, so the newest checkpoint on disk always has finite weights.
// 3. A divergence pauses the learner at this safe point for good: an "error" event names the
//    statistic, its value, the behaviour, the update and the newest valid checkpoint; summary.json
//    gets a `divergence` object; resume and step commands are ignored from then on, and stop ends
//    the run as failed without a final checkpoint. Fork from the named checkpoint to go on.
// 4. An episode a physics bound ended (the scene set StepResult::instability) is a "sim_unstable"
//    event naming the behaviour, agent, episode and what exceeded which bound.
#include "core/train/json_text.h"
#include "core/train/session.h"

namespace dojo::core {

void Session::guardUpdate(int behaviour, const rl::UpdateStats& stats) {
  // The report first (it names the loss or norm that blew up), then the weights themselves.
  if (m_divergence) return;
  std::optional<Divergence> found = firstNonFiniteStatistic(stats);
  if (!found) found = firstNonFiniteParameter(*m_learners[static_cast<std::size_t>(behaviour)]);
  if (!found) return;
  found->behaviour = behaviour;
  diverged(std::move(*found));
}

bool Session::refuseNonFiniteCheckpoint() {
  // No checkpoint once diverged; otherwise every learner's weights must be finite.
  if (m_divergence) return true;
  for (std::size_t b = 0; b < m_learners.size(); ++b)
    if (std::optional<Divergence> found = firstNonFiniteParameter(*m_learners[b])) {
      found->behaviour = static_cast<int>(b);
      diverged(std::move(*found));
      return true;
    }
  return false;
}

void Session::diverged(Divergence found) {
  // Where and what, and the checkpoint a fork should start from.
  found.behaviourName = m_env->behaviour(found.behaviour).name;
  found.step = m_steps;
  found.update = m_updates;
  const auto checkpoints = m_run.stepCheckpoints();
  if (!checkpoints.empty()) found.lastGoodCheckpoint = "checkpoints/" + checkpoints.front().second.filename().string();
  m_divergence = found;

  // Paused at this safe point; the event and the summary say why.
  m_running = false;
  m_stepBudget = -1;
  m_untilUpdate = false;
  emitEvent("error", [&](JsonObject& o) {
    o.string("reason", "diverged").string("statistic", found.statistic).string("value", found.valueText());
    o.string("behaviour", found.behaviourName).integer("update", found.update);
    o.raw("last_good_checkpoint", found.lastGoodCheckpoint.empty() ? "null" : jsonString(found.lastGoodCheckpoint));
    o.string("message", found.message());
  });
  writeSummary(RunStatus::Running);
  publishState();
}

void Session::logSimUnstable(int behaviour, const EpisodeSummary& summary) {
  emitEvent("sim_unstable", [&](JsonObject& o) {
    o.string("behaviour", m_env->behaviour(behaviour).name).integer("agent", summary.agent);
    o.integer("episode", m_episodes).integer("length", summary.length).string("reason", summary.simUnstable);
  });
}

}  // namespace dojo::core
