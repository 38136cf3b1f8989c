#pragma once
// ForkRunDialog: edits the parameters a new run forked from a checkpoint starts with.

#include <QDialog>

#include "core/train/run_config.h"

namespace dojo::widgets {
class ParamPanel;
}

namespace dojo::app {

/// A ParamPanel over the config stored in a checkpoint, with Restart fields locked (the
/// checkpoint's networks and env were built for them); OK gives the edited config.
class ForkRunDialog : public QDialog {
  Q_OBJECT

 public:
  /// Shows `base` (the checkpoint's config); `title` names the parent run and checkpoint.
  ForkRunDialog(const core::RunConfig& base, const QString& title, QWidget* parent = nullptr);

  /// The config with the edits made in the panel.
  core::RunConfig config() const;
  /// The panel, for tests.
  widgets::ParamPanel* paramPanel() const { return m_panel; }

 private:
  core::RunConfig m_base;
  widgets::ParamPanel* m_panel = nullptr;
};

}  // namespace dojo::app
