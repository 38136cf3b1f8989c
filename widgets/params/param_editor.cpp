#include "widgets/params/param_editor.h"

namespace dojo::widgets {

ParamEditor::ParamEditor(const core::ParamSpec& spec, QWidget* parent) : QWidget(parent), m_spec(spec) {
  setObjectName(QString::fromStdString(spec.key));
}

void ParamEditor::setInvalid(bool invalid) {
  // A property plus a local style sheet: the red border survives the platform style.
  QWidget* input = inputWidget();
  input->setProperty("invalid", invalid);
  input->setStyleSheet(invalid ? QStringLiteral("border: 1px solid #d33; border-radius: 2px;") : QString());
}

}  // namespace dojo::widgets
