#pragma once
// SceneSimulateController: runs the editor's "Simulate" (physics only) animated, then keeps or drops the result.

#include <memory>

#include <QObject>
#include <QTimer>

#include "core/base/render_description.h"

namespace dojo::widgets {

class SceneDocument;
class SceneSimulation;

/// Builds a SceneSimulation from the document's scene and advances it in real time (a QTimer at
/// ~30 Hz) for `duration` simulated seconds, emitting the poses of each frame. Afterwards keep()
/// pushes one KeepSimulatedPosesCommand with the settled body poses; reset() drops them.
class SceneSimulateController : public QObject {
  Q_OBJECT

 public:
  /// Simulates `document`'s scene (not owned).
  explicit SceneSimulateController(SceneDocument* document, QObject* parent = nullptr);
  ~SceneSimulateController() override;

  /// Simulated seconds per run (default 2).
  void setDuration(double seconds) { m_duration = seconds; }
  /// Simulated seconds per timer tick (default 1/30: real time); tests use larger steps.
  void setSpeed(double secondsPerTick) { m_secondsPerTick = secondsPerTick; }

  /// Starts a run; false with a message when the scene cannot be built.
  bool start(QString* error = nullptr);
  /// Runs the rest of the current run at once (no animation).
  void finishNow();
  /// True from start() until keep() or reset().
  bool isActive() const { return m_simulation != nullptr; }
  /// True once the run has reached its duration.
  bool isFinished() const { return m_finished; }
  /// Pushes the settled body poses as one undoable edit and ends the run.
  void keep();
  /// Ends the run without changing the scene.
  void reset();

 signals:
  /// The poses to draw (renderScene order).
  void posesChanged(const dojo::core::PoseSnapshot& poses);
  /// The run reached its duration: time to choose keep or reset.
  void finished();
  /// The run ended (kept or reset); the scene's own poses should be drawn again.
  void ended();

 private:
  void tick();

  SceneDocument* m_document;
  std::unique_ptr<SceneSimulation> m_simulation;
  QTimer m_timer;
  core::PoseSnapshot m_poses;
  double m_duration = 2.0;
  double m_secondsPerTick = 1.0 / 30.0;
  bool m_finished = false;
};

}  // namespace dojo::widgets
