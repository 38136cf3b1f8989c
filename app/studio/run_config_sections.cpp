#include "app/studio/run_config_sections.h"

#include <QCoreApplication>

#include "widgets/params/param_panel.h"

namespace dojo::app {

std::vector<RunConfigSection> runConfigSections() {
  // The key is the section name in config.yaml; only the title is translated.
  return {{QStringLiteral("scene"), QCoreApplication::translate("dojo::app::RunConfigSection", "Scene")},
          {QStringLiteral("algorithm"), QCoreApplication::translate("dojo::app::RunConfigSection", "Algorithm")},
          {QStringLiteral("reward"), QCoreApplication::translate("dojo::app::RunConfigSection", "Reward")},
          {QStringLiteral("trainer"), QCoreApplication::translate("dojo::app::RunConfigSection", "Trainer")}};
}

void showRunConfig(widgets::ParamPanel& panel, const core::RunConfig& config, bool withAlgorithm) {
  panel.clear();
  for (const RunConfigSection& section : runConfigSections())
    if (withAlgorithm || section.key != QStringLiteral("algorithm"))
      panel.addSection(section.key, section.title, config.section(section.key.toStdString()));
}

core::RunConfig runConfigFromPanel(const widgets::ParamPanel& panel, core::RunConfig base) {
  for (const RunConfigSection& section : runConfigSections())
    if (const core::ParamSet* edited = panel.params(section.key)) base.section(section.key.toStdString()) = *edited;
  return base;
}

}  // namespace dojo::app
