#include "widgets/params/collapsible_section_widget.h"

#include <QToolButton>
#include <QVBoxLayout>

namespace dojo::widgets {

CollapsibleSectionWidget::CollapsibleSectionWidget(const QString& title, int level, QWidget* parent) : QWidget(parent) {
  // Header: a flat, checkable tool button whose arrow tells the state.
  m_header = new QToolButton(this);
  m_header->setText(title);
  m_header->setCheckable(true);
  m_header->setChecked(true);
  m_header->setAutoRaise(true);
  m_header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_header->setArrowType(Qt::DownArrow);
  m_header->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  QFont font = m_header->font();
  font.setBold(true);
  if (level == 0) font.setPointSizeF(font.pointSizeF() * 1.1);
  m_header->setFont(font);

  // Content, indented below groups so the nesting reads.
  m_content = new QWidget(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(level == 0 ? 0 : 8, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(m_header);
  layout->addWidget(m_content);
  connect(m_header, &QToolButton::toggled, this, &CollapsibleSectionWidget::setExpanded);
}

QString CollapsibleSectionWidget::title() const { return m_header->text(); }

void CollapsibleSectionWidget::setExpanded(bool expanded) {
  m_header->setChecked(expanded);
  m_header->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
  m_content->setVisible(expanded);
}

bool CollapsibleSectionWidget::isExpanded() const { return m_header->isChecked(); }

}  // namespace dojo::widgets
