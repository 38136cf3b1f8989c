#pragma once
// SceneTreeWidget: the editor's list of bodies, robots and markers, synced with the document's selection.

#include <vector>

#include <QTreeWidget>

#include "core/sim/scene_checks.h"
#include "widgets/editor/scene_edits.h"

namespace dojo::widgets {

class SceneDocument;

/// Three groups (Bodies, Robots, Markers) with one row per item. Clicking a row selects the item in
/// the document; the document's selection is shown here. F2 or a double click renames (through a
/// RenameItemCommand); items named in a warning get a warning icon with the messages as tooltip.
class SceneTreeWidget : public QTreeWidget {
  Q_OBJECT

 public:
  /// Shows `document` (not owned; it must outlive the widget).
  explicit SceneTreeWidget(SceneDocument* document, QWidget* parent = nullptr);

  /// Marks the items the warnings name.
  void setWarnings(const std::vector<sim::SceneWarning>& warnings);
  /// The row of an item, or nullptr.
  QTreeWidgetItem* itemFor(const SceneItem& item) const;
  /// Locks renaming (while training runs).
  void setReadOnly(bool readOnly);

 signals:
  /// A rename was refused (message for the status line).
  void editRefused(const QString& message);

 private:
  void rebuild();
  void showSelection();
  void onItemChanged(QTreeWidgetItem* row, int column);

  SceneDocument* m_document;
  QTreeWidgetItem* m_groups[3] = {nullptr, nullptr, nullptr};
  std::vector<sim::SceneWarning> m_warnings;
  bool m_rebuilding = false;
  bool m_readOnly = false;
};

}  // namespace dojo::widgets
