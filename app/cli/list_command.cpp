// robodojo list scenes | algos | params SCENE|ALGO|trainer
#include <algorithm>
#include <cmath>
#include <iostream>

#include "app/app_catalog.h"
#include "app/cli/command.h"
#include "core/base/text_match.h"
#include "core/env/scene_registry.h"
#include "core/rl/common/algorithm.h"
#include "core/train/run_config.h"

namespace dojo::app {
namespace {

using Row = std::vector<std::string>;

// Prints rows as aligned columns; the last column is not padded.
void printTable(const std::vector<Row>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c + 1 < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], row[c].size());
    }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << line << '\n';
  }
  std::cout << std::flush;
}

std::string bound(double x, bool integral) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (integral && std::fabs(x) < 9e18) return std::to_string(static_cast<long long>(std::llround(x)));
  return core::formatParamValue(x);
}

// "[min, max]" for numbers, "a|b|c" for choices, "-" when unbounded or not applicable.
std::string rangeText(const core::ParamSpec& spec) {
  if (!spec.choices.empty()) {
    std::string out;
    for (const auto& c : spec.choices) out += (out.empty() ? "" : "|") + c;
    return out;
  }
  if (spec.type == core::ParamType::Bool || spec.type == core::ParamType::String) return "-";
  if (std::isinf(spec.min) && std::isinf(spec.max)) return "-";
  const bool integral = spec.type == core::ParamType::Int || spec.type == core::ParamType::IntList;
  return "[" + bound(spec.min, integral) + ", " + bound(spec.max, integral) + "]";
}

void addParamRows(std::vector<Row>& rows, const std::string& section, const std::vector<core::ParamSpec>& specs) {
  for (const auto& spec : specs)
    rows.push_back({section + "." + spec.key, core::paramTypeName(spec.type), core::formatParamValue(spec.defaultValue),
                    rangeText(spec), core::applyWhenName(spec.when), spec.help});
}

class ListCommand final : public Command {
 public:
  CLI::App* declare(CLI::App& parent) override {
    m_sub = parent.add_subcommand("list", "List scenes, algorithms or the parameters of one of them.");
    m_sub->require_subcommand(1);
    m_scenes = m_sub->add_subcommand("scenes", "Registered scenes.");
    m_algos = m_sub->add_subcommand("algos", "Registered algorithms.");
    m_params = m_sub->add_subcommand("params", "Parameters of a scene, an algorithm, or the trainer.");
    m_params->add_option("name", m_name, "A scene id, an algorithm id, or 'trainer'.")->required();
    return m_sub;
  }

  int run() override {
    std::vector<Row> rows;
    if (m_scenes->parsed()) {
      rows.push_back({"id", "name", "default algo", "description"});
      for (const auto& scene : appCatalog().scenes.entries())
        rows.push_back({scene.id, scene.displayName, scene.defaultAlgorithm.empty() ? "-" : scene.defaultAlgorithm,
                        scene.description});
    } else if (m_algos->parsed()) {
      rows.push_back({"id", "name", "description"});
      for (const auto& algo : appCatalog().algorithms.entries())
        rows.push_back({algo.id, algo.displayName, algo.description});
    } else {
      rows.push_back({"key", "type", "default", "range", "when", "help"});
      appendParams(rows);
    }
    printTable(rows);
    return kExitOk;
  }

 private:
  void appendParams(std::vector<Row>& rows) const {
    // A scene lists its parameters and its reward weights; an algorithm its hyperparameters.
    if (m_name == "trainer") return addParamRows(rows, "trainer", core::paramSpecsOf<core::TrainerConfig>());
    if (const core::SceneEntry* scene = appCatalog().scenes.findOrNull(m_name)) {
      const auto specs = scene->paramSpecs ? scene->paramSpecs() : std::vector<core::ParamSpec>{};
      addParamRows(rows, "scene", specs);
      addParamRows(rows, "reward", core::rewardWeightSpecs(core::sceneRewardTerms(*scene, core::ParamSet(specs))));
      return;
    }
    if (const rl::AlgorithmEntry* algo = appCatalog().algorithms.findOrNull(m_name))
      return addParamRows(rows, "algorithm", algo->paramSpecs ? algo->paramSpecs() : std::vector<core::ParamSpec>{});
    std::vector<std::string> names = appCatalog().scenes.ids();
    for (const auto& id : appCatalog().algorithms.ids()) names.push_back(id);
    names.push_back("trainer");
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw core::InputError(
        {"", 0, 0, "list params"},
        "unknown name '" + m_name + "'" + core::didYouMean(m_name, names) + "; expected one of: " + known);
  }

  CLI::App* m_sub = nullptr;
  CLI::App* m_scenes = nullptr;
  CLI::App* m_algos = nullptr;
  CLI::App* m_params = nullptr;
  std::string m_name;
};

}  // namespace

std::unique_ptr<Command> makeListCommand() { return std::make_unique<ListCommand>(); }

}  // namespace dojo::app
