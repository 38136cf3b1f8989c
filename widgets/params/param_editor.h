#pragma once
// ParamEditor: the input widget of one parameter, showing a value and reporting what the user entered.

#include <QMetaType>
#include <QString>
#include <QWidget>

#include "core/params/param_spec.h"

Q_DECLARE_METATYPE(dojo::core::ParamValue)

namespace dojo::widgets {

/// Base of the per-type editors made by createParamEditor. An editor never validates: it reports a
/// typed value (valueEntered) or raw text (textEntered) and its owner accepts or refuses it.
class ParamEditor : public QWidget {
  Q_OBJECT

 public:
  /// Creates an editor for `spec` (kept by copy).
  explicit ParamEditor(const core::ParamSpec& spec, QWidget* parent = nullptr);

  /// The spec being edited.
  const core::ParamSpec& spec() const { return m_spec; }
  /// Displays a value without emitting anything; a value of the wrong type is ignored.
  virtual void showValue(const core::ParamValue& value) = 0;
  /// Marks the editor as holding refused input (red border) or clears the mark.
  virtual void setInvalid(bool invalid);
  /// The widget that should get keyboard focus (and the red border).
  virtual QWidget* inputWidget() const = 0;

 signals:
  /// The user committed a typed value (toggle, spin box step, combo choice, slider release).
  void valueEntered(const dojo::core::ParamValue& value);
  /// The user committed text to be parsed like YAML (Return or focus loss in a line edit).
  void textEntered(const QString& text);

 protected:
  /// True while showValue runs, so widget signals it triggers are not reported as user input.
  bool m_showing = false;

 private:
  core::ParamSpec m_spec;
};

}  // namespace dojo::widgets
