// robodojo replay FILE [--info] [--rescore key=w,...]
//
// The file is read and validated first, so a bad file exits with 2 and one line naming it before
// any window opens. Then: --info and --rescore print to standard output; without them the replay
// player opens when the studio is built in and a display is there, else the --info text is printed.
#include "app/cli/replay_command.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/cli/command.h"
#include "core/base/input_error.h"
#include "core/train/json_text.h"
#include "core/train/replay_file.h"
#include "core/train/replay_rescore.h"

namespace dojo::app {
namespace {

ReplayWindowOpener& opener() {
  static ReplayWindowOpener instance;
  return instance;
}

bool displayAvailable() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
    if (const char* value = std::getenv(name); value && *value) return true;
  // An explicit Qt platform (offscreen, vnc, ...) also works without an X display.
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  return platform && *platform;
}

std::string num(double value) { return core::formatNumber(value); }

// Six significant digits, for the statistics table.
std::string shortNum(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

// One row of the per-step statistics table: min, mean, max and sum over the steps.
template <class Row>
void printStatsRow(const std::string& label, const Row& values) {
  std::cout << padded(label, 22);
  if (values.size() == 0) {
    std::cout << "(no steps)\n";
    return;
  }
  const double sum = values.template cast<double>().sum();
  std::cout << padded(shortNum(values.minCoeff()), 14) << padded(shortNum(sum / static_cast<double>(values.size())), 14)
            << padded(shortNum(values.maxCoeff()), 14) << shortNum(sum) << "\n";
}

void printInfo(const std::string& path, const core::ReplayEpisode& e) {
  // Header summary.
  const core::ReplayHeader& h = e.header;
  std::cout << "replay: " << path << "\n";
  std::cout << "scene: " << h.sceneId << "  algorithm: " << h.algorithmId
            << "  run: " << (h.runId.empty() ? "?" : h.runId) << "  seed: " << h.seed << "\n";
  if (h.source == core::ReplaySource::Evaluation)
    std::cout << "evaluation episode at step " << h.runStep;
  else
    std::cout << "training episode " << h.episode << " (ended at step " << h.runStep << ")";
  std::cout << ", behaviour " << h.behaviourName << ", agent " << h.agent
            << ", kept as: " << (h.reasons.empty() ? "-" : h.reasons) << "\n";
  std::cout << "steps: " << e.steps() << " (" << num(e.steps() * h.timeStepSeconds) << " s at "
            << num(h.timeStepSeconds) << " s/step), ended by " << (h.truncated ? "truncation" : "termination")
            << (h.success ? ", success" : "") << "\n";
  std::cout << "return: " << num(h.recordedReturn) << (h.weightsChanged ? " (weights edited during the episode)" : "")
            << "\n";
  std::cout << "observation: " << e.observations.rows() << " values ("
            << (h.observationsNormalized ? "normalized" : "raw") << "), action: " << e.actions.rows()
            << " values, bodies: " << e.bodies() << "\n";
  std::cout << "reward terms:";
  for (const auto& term : h.terms) std::cout << " " << term.key << " (weight " << num(term.weight) << ")";
  std::cout << (h.terms.empty() ? " none\n" : "\n");

  // Per-step statistics.
  std::cout << "\n"
            << padded("per step", 22) << padded("min", 14) << padded("mean", 14) << padded("max", 14) << "sum\n";
  printStatsRow("reward", e.rewards);
  for (std::size_t k = 0; k < h.terms.size(); ++k)
    printStatsRow("reward/" + h.terms[k].key, e.termValues.row(static_cast<Eigen::Index>(k)));
  for (Eigen::Index i = 0; i < e.actions.rows(); ++i)
    printStatsRow("action[" + std::to_string(i) + "]", e.actions.row(i));
  for (Eigen::Index i = 0; i < e.observations.rows(); ++i)
    printStatsRow("observation[" + std::to_string(i) + "]", e.observations.row(i));
}

void printRescore(const core::ReplayEpisode& e, const std::map<std::string, double>& changes) {
  const core::RescoreResult result = core::rescoreEpisode(e, changes);
  // Per term: old and new weight and the weighted sum over the episode under each.
  std::cout << padded("term", 22) << padded("old weight", 14) << padded("new weight", 14) << padded("old sum", 14)
            << "new sum\n";
  for (std::size_t k = 0; k < e.header.terms.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const double termSum = e.termValues.row(row).sum();
    const double oldWeight = e.header.terms[k].weight, newWeight = result.weights[row];
    std::cout << padded(e.header.terms[k].key, 22) << padded(shortNum(oldWeight), 14) << padded(shortNum(newWeight), 14)
              << padded(shortNum(oldWeight * termSum), 14) << shortNum(newWeight * termSum) << "\n";
  }
  std::cout << "old return: " << num(result.oldReturn) << "\n";
  std::cout << "new return: " << num(result.newReturn) << "\n";
  std::cout << "change: " << num(result.newReturn - result.oldReturn) << "\n";
}

class ReplayCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    CLI::App* sub =
        parent.add_subcommand("replay", "Open a recorded episode (.dreplay) in the player, or summarize it.");
    sub->add_option("file", m_file, "The replay file (a run's replays/*.dreplay).")->required();
    sub->add_flag("--info", m_info, "Print the header and per-step statistics instead of opening the player.");
    sub->add_option("--rescore", m_rescore,
                    "Re-score with changed weights, e.g. alive=2,angle=-0.5: prints old and new return.");
    return sub;
  }

  int run() override {
    // Validate everything before opening any window.
    const core::ReplayEpisode episode = core::readReplayFile(m_file);
    std::map<std::string, double> changes;
    if (!m_rescore.empty()) {
      changes = core::parseWeightList(m_rescore, "--rescore");
      core::rescoreWeights(episode, changes);
    }
    if (!m_info && m_rescore.empty() && opener() && displayAvailable()) return opener()(m_file);
    if (m_info || m_rescore.empty()) printInfo(m_file, episode);
    if (!m_rescore.empty()) {
      if (m_info) std::cout << "\n";
      printRescore(episode, changes);
    }
    std::cout << std::flush;
    return kExitOk;
  }

 private:
  std::string m_file, m_rescore;
  bool m_info = false;
};

}  // namespace

void setReplayWindowOpener(ReplayWindowOpener function) { opener() = std::move(function); }

std::unique_ptr<Command> makeReplayCommand() { return std::make_unique<ReplayCommand>(); }

}  // namespace dojo::app
