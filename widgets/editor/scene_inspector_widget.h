#pragma once
// SceneInspectorWidget: the selected item's properties as a ParamPanel form; edits become undo commands.

#include <QWidget>

#include "widgets/editor/scene_edits.h"

class QLabel;

namespace dojo::widgets {

class ParamPanel;
class SceneDocument;

/// Shows the document's selected item with the same ParamPanel as the training parameters:
/// section "Body", "Robot" (plus "Robot parameters", the builder's ParamSpecs) or "Marker". A valid
/// edit is pushed as a SetPropertyCommand; one the scene refuses (a plane with mass, a taken name)
/// puts the old value back and is reported with editRefused.
class SceneInspectorWidget : public QWidget {
  Q_OBJECT

 public:
  /// Section keys of the form (their titles are translated: "Body", "Robot", ...).
  static constexpr const char* kBodySection = "body";
  static constexpr const char* kRobotSection = "robot";
  static constexpr const char* kRobotParamsSection = "robot_params";
  static constexpr const char* kMarkerSection = "marker";

  /// Shows `document` (not owned; it must outlive the widget).
  explicit SceneInspectorWidget(SceneDocument* document, QWidget* parent = nullptr);

  /// The form (for tests: field(section, key)).
  ParamPanel* panel() const { return m_panel; }
  /// The item shown (invalid for none).
  SceneItem shownItem() const { return m_shown; }
  /// Locks every field (while training runs).
  void setReadOnly(bool readOnly);

 signals:
  /// An edit was refused (message for the status line).
  void editRefused(const QString& message);

 private:
  void refresh();
  void rebuild();
  void onParamEdited(const QString& section, const QString& key, const core::ParamValue& newValue,
                     const core::ParamValue& oldValue);

  SceneDocument* m_document;
  ParamPanel* m_panel;
  QLabel* m_title;
  SceneItem m_shown;
  bool m_inEdit = false;
  bool m_readOnly = false;
};

}  // namespace dojo::widgets
