#include "app/studio/fork_run_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/params/param_panel.h"

namespace dojo::app {

const std::vector<std::pair<QString, std::string>>& configSectionTitles() {
  static const std::vector<std::pair<QString, std::string>> titles = {
      {"Scene", "scene"}, {"Algorithm", "algorithm"}, {"Reward", "reward"}, {"Trainer", "trainer"}};
  return titles;
}

ForkRunDialog::ForkRunDialog(const core::RunConfig& base, const QString& title, QWidget* parent)
    : QDialog(parent), m_base(base) {
  setWindowTitle("Fork run");
  auto* heading = new QLabel(title, this);
  heading->setWordWrap(true);
  auto* note = new QLabel(
      "The fork continues from the checkpoint with these values; each change is applied at "
      "its first step and logged as an edit. Locked fields need a new run.",
      this);
  note->setWordWrap(true);

  // One section per config section; Restart fields locked as during training.
  m_panel = new widgets::ParamPanel(this);
  for (const auto& [sectionTitle, name] : configSectionTitles()) m_panel->addSection(sectionTitle, base.section(name));
  m_panel->setTrainingActive(true);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText("Fork and train");
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(heading);
  layout->addWidget(note);
  layout->addWidget(m_panel, 1);
  layout->addWidget(buttons);
  resize(460, 640);
}

core::RunConfig ForkRunDialog::config() const {
  core::RunConfig config = m_base;
  for (const auto& [sectionTitle, name] : configSectionTitles())
    if (const core::ParamSet* edited = m_panel->params(sectionTitle)) config.section(name) = *edited;
  return config;
}

}  // namespace dojo::app
