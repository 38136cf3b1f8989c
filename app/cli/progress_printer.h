#pragma once
// Training progress on the console: a redrawn bar on a terminal, plain periodic lines otherwise.

#include <mutex>
#include <ostream>

#include "core/train/session_callback.h"

namespace dojo::app {

/// Prints a session's progress. On a terminal the main thread calls draw() a few times a second
/// to redraw one status line; otherwise onProgress() prints one line every trainer.log_every
/// steps. Evaluations and the end of the run get a line of their own either way.
class ProgressPrinter final : public core::SessionCallback {
 public:
  /// Prints to `out`; `terminal` selects the redrawn bar.
  ProgressPrinter(std::ostream& out, bool terminal);

  void onProgress(const core::SessionState& state) override;
  void onEvaluation(const core::EvalResult& result, bool best) override;
  /// Redraws the status line (terminal mode only; does nothing otherwise).
  void draw(const core::SessionState& state);
  /// Prints the closing line of a run; `stepsPerEnvStep` (the agents every env step advances)
  /// explains a step count above the requested one ("16 steps (requested 10; ...)").
  void printFinal(const core::SessionState& state, const std::string& runDir, int stepsPerEnvStep = 1);

 private:
  void clearBar();

  std::ostream& m_out;
  bool m_terminal;
  bool m_barShown = false;
  std::mutex m_mutex;
};

}  // namespace dojo::app
