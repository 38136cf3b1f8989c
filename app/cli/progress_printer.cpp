#include "app/cli/progress_printer.h"

#include <cstdio>
#include <string>

#include "app/cli/cli_support.h"

namespace dojo::app {
namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string meanReturnText(const core::SessionState& state) {
  return state.recentEpisodes > 0 ? fixed(state.meanReturn, 2) : std::string("-");
}

double fraction(const core::SessionState& state) {
  return state.totalSteps > 0 ? std::min(1.0, static_cast<double>(state.steps) / static_cast<double>(state.totalSteps))
                              : 0.0;
}

}  // namespace

ProgressPrinter::ProgressPrinter(std::ostream& out, bool terminal) : m_out(out), m_terminal(terminal) {}

void ProgressPrinter::onProgress(const core::SessionState& state) {
  if (m_terminal) return;
  std::lock_guard lock(m_mutex);
  m_out << "step " << state.steps << "/" << state.totalSteps << " (" << fixed(100.0 * fraction(state), 0) << "%)  "
        << fixed(state.stepsPerSecond, 0) << " steps/s  episodes " << state.episodes << "  mean return "
        << meanReturnText(state) << "  ETA " << formatDuration(state.etaSeconds) << std::endl;
}

void ProgressPrinter::onEvaluation(const core::EvalResult& result, bool best) {
  std::lock_guard lock(m_mutex);
  clearBar();
  m_out << "eval at step " << result.step << ": mean return " << fixed(result.meanReturn, 2) << " +- "
        << fixed(result.stdReturn, 2) << ", mean length " << fixed(result.meanLength, 1);
  if (result.definesSuccess) m_out << ", success " << fixed(100.0 * result.successRate, 0) << "%";
  m_out << (best ? " (new best)" : "") << std::endl;
}

void ProgressPrinter::draw(const core::SessionState& state) {
  if (!m_terminal) return;
  // [#####-----]  45%  4500/10000  1234 steps/s  ep 56  return 12.34  ETA 0:12
  std::lock_guard lock(m_mutex);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction(state) * kWidth);
  std::string bar = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                    std::string(static_cast<std::size_t>(kWidth - filled), '-') + "]";
  m_out << "\r\033[K" << bar << " " << fixed(100.0 * fraction(state), 0) << "%  " << state.steps << "/"
        << state.totalSteps << "  " << fixed(state.stepsPerSecond, 0) << " steps/s  ep " << state.episodes
        << "  return " << meanReturnText(state) << "  ETA " << formatDuration(state.etaSeconds)
        << (state.phase == core::SessionState::Phase::Paused ? "  (paused)" : "") << std::flush;
  m_barShown = true;
}

void ProgressPrinter::printFinal(const core::SessionState& state, const std::string& runDir, int stepsPerEnvStep) {
  std::lock_guard lock(m_mutex);
  clearBar();
  m_out << core::runStatusName(state.status) << ": " << state.steps << " steps";
  // A finished run overshoots the request to the next whole env step of every agent.
  if (state.steps > state.totalSteps && state.status == core::RunStatus::Finished)
    m_out << " (requested " << state.totalSteps << "; every env step advances all " << stepsPerEnvStep
          << " agents, so the run ended at the next multiple of " << stepsPerEnvStep << ")";
  m_out << ", " << state.episodes << " episodes, mean return " << meanReturnText(state) << " (last "
        << state.recentEpisodes << " episodes), " << fixed(state.wallTime, 1) << " s; run folder " << runDir
        << std::endl;
}

void ProgressPrinter::clearBar() {
  if (!m_barShown) return;
  m_out << "\r\033[K";
  m_barShown = false;
}

}  // namespace dojo::app
