#include "app/studio/fork_run_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/studio/run_config_sections.h"
#include "widgets/params/param_panel.h"

namespace dojo::app {

ForkRunDialog::ForkRunDialog(const core::RunConfig& base, const QString& title, QWidget* parent)
    : QDialog(parent), m_base(base) {
  setWindowTitle(tr("Fork run"));
  auto* heading = new QLabel(title, this);
  heading->setWordWrap(true);
  auto* note = new QLabel(tr("The fork continues from the checkpoint with these values; each change is applied at "
                             "its first step and logged as an edit. Locked fields need a new run."),
                          this);
  note->setWordWrap(true);

  // One section per config section; Restart fields locked as during training.
  m_panel = new widgets::ParamPanel(this);
  showRunConfig(*m_panel, base);
  m_panel->setTrainingActive(true);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Fork and train"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(heading);
  layout->addWidget(note);
  layout->addWidget(m_panel, 1);
  layout->addWidget(buttons);
  resize(460, 640);
}

core::RunConfig ForkRunDialog::config() const { return runConfigFromPanel(*m_panel, m_base); }

}  // namespace dojo::app
