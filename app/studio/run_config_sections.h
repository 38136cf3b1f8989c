#pragma once
// The sections of a run config as a ParamPanel shows them: stable keys, translated titles.

#include <vector>

#include <QString>

#include "core/train/run_config.h"

namespace dojo::widgets {
class ParamPanel;
}

namespace dojo::app {

/// One section of a run config in a parameter panel.
struct RunConfigSection {
  QString key;    ///< The config section name and the panel's section key ("scene", "algorithm", ...).
  QString title;  ///< The translated heading shown to the user.
};

/// The run config's sections in display order: scene, algorithm, reward, trainer.
std::vector<RunConfigSection> runConfigSections();

/// Replaces the panel's sections with one per config section of `config` (without the algorithm's
/// when `withAlgorithm` is false: a played model file has none to tune).
void showRunConfig(widgets::ParamPanel& panel, const core::RunConfig& config, bool withAlgorithm = true);

/// `base` with each config section replaced by the panel's values of the section with that key.
core::RunConfig runConfigFromPanel(const widgets::ParamPanel& panel, core::RunConfig base);

}  // namespace dojo::app
