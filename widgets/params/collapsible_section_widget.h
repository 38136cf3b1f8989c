#pragma once
// CollapsibleSectionWidget: a titled header that shows or hides the widget below it.

#include <QWidget>

class QToolButton;

namespace dojo::widgets {

/// A header button with an arrow and a title over a content widget; clicking the header folds the
/// content away. Used for the panel's sections (level 0) and their groups (level 1).
class CollapsibleSectionWidget : public QWidget {
  Q_OBJECT

 public:
  /// Creates an expanded section; level 0 draws a bold, larger title.
  CollapsibleSectionWidget(const QString& title, int level, QWidget* parent = nullptr);

  /// The title shown in the header.
  QString title() const;
  /// The widget to fill with the section's contents (give it a layout).
  QWidget* content() const { return m_content; }
  /// Shows or hides the content.
  void setExpanded(bool expanded);
  /// True when the content is shown.
  bool isExpanded() const;
  /// The header button (for tests and keyboard focus).
  QToolButton* header() const { return m_header; }

 private:
  QToolButton* m_header = nullptr;
  QWidget* m_content = nullptr;
};

}  // namespace dojo::widgets
