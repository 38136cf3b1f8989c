#include "widgets/editor/scene_simulate_controller.h"

#include <cmath>

#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_simulation.h"

namespace dojo::widgets {

SceneSimulateController::SceneSimulateController(SceneDocument* document, QObject* parent)
    : QObject(parent), m_document(document) {
  m_timer.setInterval(33);
  connect(&m_timer, &QTimer::timeout, this, &SceneSimulateController::tick);
}

SceneSimulateController::~SceneSimulateController() = default;

bool SceneSimulateController::start(QString* error) {
  reset();
  try {
    m_simulation = std::make_unique<SceneSimulation>(m_document->scene());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  m_finished = false;
  m_timer.start();
  return true;
}

void SceneSimulateController::tick() {
  if (!m_simulation || m_finished) return;
  // Whole physics steps worth one tick of simulated time, never past the duration.
  const double dt = m_simulation->timeStep();
  const double target = std::min(m_duration, m_simulation->time() + m_secondsPerTick);
  const int steps = std::max(0, static_cast<int>(std::llround((target - m_simulation->time()) / dt)));
  m_simulation->step(steps);
  m_simulation->poses(m_poses);
  emit posesChanged(m_poses);
  if (m_simulation->time() + 0.5 * dt >= m_duration || steps == 0) {
    m_finished = true;
    m_timer.stop();
    emit finished();
  }
}

void SceneSimulateController::finishNow() {
  if (!m_simulation || m_finished) return;
  const double secondsPerTick = m_secondsPerTick;
  m_secondsPerTick = m_duration;
  tick();
  m_secondsPerTick = secondsPerTick;
}

void SceneSimulateController::keep() {
  if (!m_simulation) return;
  const std::vector<core::Pose> poses = m_simulation->bodyPoses();
  m_simulation.reset();
  m_timer.stop();
  m_document->push(new KeepSimulatedPosesCommand(m_document, poses));
  emit ended();
}

void SceneSimulateController::reset() {
  if (!m_simulation) return;
  m_simulation.reset();
  m_timer.stop();
  emit ended();
}

}  // namespace dojo::widgets
