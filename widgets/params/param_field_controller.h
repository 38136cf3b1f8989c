#pragma once
// ParamFieldController: one parameter's row in the panel — label, editor, unit, apply mark, reset, error.

#include <QObject>

#include "core/params/param_set.h"
#include "widgets/params/param_editor.h"

class QGridLayout;
class QLabel;
class QToolButton;

namespace dojo::widgets {

/// Owns the logic of one field: it validates what the editor reports (typed values with
/// ParamSet::validate, text with ParamSet::setFromText), refuses bad input in place with the
/// reason, and emits `edited` only for valid changes. Its widgets live in the group's grid.
class ParamFieldController : public QObject {
  Q_OBJECT

 public:
  /// Grid columns used by a field.
  enum Column { LabelColumn, EditorColumn, UnitColumn, MarkColumn, ResetColumn };

  /// Builds the field's widgets into `row` of `grid` (and the error message into row + 1), showing
  /// `value`, which must be valid for `spec`.
  ParamFieldController(const core::ParamSpec& spec, const core::ParamValue& value, QGridLayout* grid, int row,
                       QObject* parent = nullptr);

  /// The spec of the field.
  const core::ParamSpec& spec() const { return m_spec; }
  /// The last accepted value.
  const core::ParamValue& value() const { return m_value; }
  /// Shows a (valid) value and clears any error, without emitting `edited`.
  void setValue(const core::ParamValue& value);
  /// Locks or unlocks editing (used for Restart fields while training runs).
  void setLocked(bool locked);
  /// True while editing is locked.
  bool isLocked() const { return m_locked; }
  /// Goes back to the spec's default, as the reset button does (emits `edited` when it changes).
  void resetToDefault();

  /// True while refused input is shown.
  bool hasError() const { return !m_error.isEmpty(); }
  /// The reason the last input was refused, or empty.
  QString errorText() const { return m_error; }

  /// The editor widget.
  ParamEditor* editor() const { return m_editor; }
  /// The reset-to-default button.
  QToolButton* resetButton() const { return m_reset; }
  /// The Live / NextEpisode / Restart (or "locked") mark.
  QLabel* markLabel() const { return m_mark; }
  /// The red message under the editor (hidden while there is no error).
  QLabel* errorLabel() const { return m_errorLabel; }

 signals:
  /// The user changed the value to a valid new one.
  void edited(const dojo::core::ParamValue& newValue, const dojo::core::ParamValue& oldValue);

 private:
  void onValueEntered(const core::ParamValue& value);
  void onTextEntered(const QString& text);
  void accept(const core::ParamValue& value);
  void refuse(const QString& reason);
  void clearError();
  void updateMark();
  void updateResetButton();

  core::ParamSpec m_spec;
  /// A one-spec set used to parse and check text without touching the real values.
  core::ParamSet m_scratch;
  core::ParamValue m_value;
  bool m_locked = false;
  QString m_error;

  QLabel* m_label = nullptr;
  ParamEditor* m_editor = nullptr;
  QLabel* m_unit = nullptr;
  QLabel* m_mark = nullptr;
  QToolButton* m_reset = nullptr;
  QLabel* m_errorLabel = nullptr;
};

}  // namespace dojo::widgets
