#include "widgets/params/param_field_controller.h"

#include <cmath>

#include <QGridLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>

#include "widgets/params/param_editor_factory.h"

namespace dojo::widgets {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// The tooltip: the help sentence, then key, default, range and when an edit applies.
QString tooltipFor(const core::ParamSpec& spec) {
  QString tip = qs(spec.help);
  tip += QStringLiteral("\n\nkey: %1\ndefault: %2").arg(qs(spec.key), qs(core::formatParamValue(spec.defaultValue)));
  if (std::isfinite(spec.min) || std::isfinite(spec.max))
    tip += QStringLiteral("\nrange: [%1, %2]")
               .arg(qs(core::formatParamValue(spec.min)), qs(core::formatParamValue(spec.max)));
  if (!spec.unit.empty()) tip += QStringLiteral("\nunit: %1").arg(qs(spec.unit));
  tip += QStringLiteral("\napplies: %1").arg(QString::fromLatin1(core::applyWhenName(spec.when)));
  return tip;
}

}  // namespace

ParamFieldController::ParamFieldController(const core::ParamSpec& spec, const core::ParamValue& value,
                                           QGridLayout* grid, int row, QObject* parent)
    : QObject(parent), m_spec(spec), m_scratch({spec}), m_value(value) {
  QWidget* owner = grid->parentWidget();
  const QString tip = tooltipFor(spec);

  // Label, editor and unit.
  m_label = new QLabel(qs(spec.label.empty() ? spec.key : spec.label), owner);
  m_label->setToolTip(tip);
  m_editor = createParamEditor(spec, owner);
  m_editor->setToolTip(tip);
  m_editor->showValue(value);
  m_label->setBuddy(m_editor->inputWidget());
  m_unit = new QLabel(qs(spec.unit), owner);

  // The apply mark and the reset button.
  m_mark = new QLabel(owner);
  m_mark->setAlignment(Qt::AlignCenter);
  m_reset = new QToolButton(owner);
  m_reset->setIcon(owner->style()->standardIcon(QStyle::SP_BrowserReload));
  if (m_reset->icon().isNull()) m_reset->setText(QStringLiteral("↺"));
  m_reset->setAutoRaise(true);
  m_reset->setToolTip(tr("Reset to default (%1)").arg(qs(core::formatParamValue(spec.defaultValue))));

  // The error message, under the editor, hidden until input is refused.
  m_errorLabel = new QLabel(owner);
  m_errorLabel->setWordWrap(true);
  m_errorLabel->setStyleSheet(QStringLiteral("color: #d33;"));
  m_errorLabel->hide();

  grid->addWidget(m_label, row, LabelColumn);
  grid->addWidget(m_editor, row, EditorColumn);
  grid->addWidget(m_unit, row, UnitColumn);
  grid->addWidget(m_mark, row, MarkColumn);
  grid->addWidget(m_reset, row, ResetColumn);
  grid->addWidget(m_errorLabel, row + 1, EditorColumn, 1, 4);

  connect(m_editor, &ParamEditor::valueEntered, this, &ParamFieldController::onValueEntered);
  connect(m_editor, &ParamEditor::textEntered, this, &ParamFieldController::onTextEntered);
  connect(m_reset, &QToolButton::clicked, this, &ParamFieldController::resetToDefault);
  updateMark();
  updateResetButton();
}

void ParamFieldController::setValue(const core::ParamValue& value) {
  m_value = value;
  m_editor->showValue(value);
  clearError();
  updateResetButton();
}

void ParamFieldController::setLocked(bool locked) {
  m_locked = locked;
  m_editor->setEnabled(!locked);
  updateMark();
  updateResetButton();
}

void ParamFieldController::resetToDefault() { accept(m_spec.defaultValue); }

void ParamFieldController::onValueEntered(const core::ParamValue& value) {
  // Typed values still go through the spec's checks (range, choices).
  try {
    core::ParamSet::validate(m_spec, value, core::InputLocation{{}, 0, 0, m_spec.key});
  } catch (const core::InputError& e) {
    refuse(qs(e.message()));
    return;
  }
  accept(value);
}

void ParamFieldController::onTextEntered(const QString& text) {
  // Text is parsed exactly like `--set key=value`, so the reasons match the CLI's.
  try {
    m_scratch.setFromText(m_spec.key, text.trimmed().toStdString());
  } catch (const core::InputError& e) {
    refuse(qs(e.message()));
    return;
  }
  accept(m_scratch.value(m_spec.key));
}

void ParamFieldController::accept(const core::ParamValue& value) {
  if (m_locked) {
    refuse(tr("locked while training runs; takes effect in a new run"));
    m_editor->showValue(m_value);
    return;
  }
  clearError();
  // Show the canonical form (e.g. "3e-4" → "0.0003"); only a real change is an edit.
  m_editor->showValue(value);
  if (value == m_value) return;
  const core::ParamValue old = m_value;
  m_value = value;
  updateResetButton();
  emit edited(m_value, old);
}

void ParamFieldController::refuse(const QString& reason) {
  // The refused input stays in the editor so the user can fix it.
  m_error = reason;
  m_errorLabel->setText(reason);
  m_errorLabel->show();
  m_editor->setInvalid(true);
}

void ParamFieldController::clearError() {
  if (m_error.isEmpty()) return;
  m_error.clear();
  m_errorLabel->clear();
  m_errorLabel->hide();
  m_editor->setInvalid(false);
}

void ParamFieldController::updateMark() {
  // A small badge: colour and text tell when an edit applies.
  QString text, color, tip;
  switch (m_spec.when) {
    case core::ApplyWhen::Live:
      text = tr("live"), color = QStringLiteral("#2e8b57"), tip = tr("Applies at once, also while training.");
      break;
    case core::ApplyWhen::NextEpisode:
      text = tr("episode"), color = QStringLiteral("#3a6ea5"), tip = tr("Applies when the next episode starts.");
      break;
    case core::ApplyWhen::Restart:
      text = tr("restart"), color = QStringLiteral("#b8860b"), tip = tr("Applies only to a new run.");
      break;
  }
  if (m_locked)
    text = tr("locked"), color = QStringLiteral("#777"),
    tip = tr("Locked while training runs: applies only to a new run.");
  m_mark->setText(text);
  m_mark->setToolTip(tip);
  m_mark->setStyleSheet(
      QStringLiteral("color: white; background: %1; border-radius: 3px; padding: 0 4px; font-size: 8pt;").arg(color));
}

void ParamFieldController::updateResetButton() { m_reset->setEnabled(!m_locked && m_value != m_spec.defaultValue); }

}  // namespace dojo::widgets
