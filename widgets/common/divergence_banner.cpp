// DivergenceBanner: a warning-coloured frame with the divergence message and its two buttons.
#include "widgets/common/divergence_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace dojo::widgets {

DivergenceBanner::DivergenceBanner(QWidget* parent) : QFrame(parent) {
  // Message on the left (wrapping), the actions on the right; hidden until a run diverges.
  setObjectName("divergenceBanner");
  setFrameShape(QFrame::StyledPanel);
  setStyleSheet("#divergenceBanner { background: #fde7e4; border: 1px solid #d9534f; }");
  auto* layout = new QHBoxLayout(this);
  m_text = new QLabel(this);
  m_text->setObjectName("divergenceMessage");
  m_text->setWordWrap(true);
  m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_fork = new QPushButton(tr("Fork from last good checkpoint…"), this);
  m_fork->setObjectName("forkFromLastGood");
  m_dismiss = new QPushButton(tr("Dismiss"), this);
  m_dismiss->setObjectName("dismissDivergence");
  layout->addWidget(m_text, 1);
  layout->addWidget(m_fork);
  layout->addWidget(m_dismiss);
  connect(m_fork, &QPushButton::clicked, this, &DivergenceBanner::forkRequested);
  connect(m_dismiss, &QPushButton::clicked, this, &QWidget::hide);
  hide();
}

void DivergenceBanner::showDivergence(const QString& message, bool canFork) {
  m_text->setText(tr("Training diverged: %1").arg(message));
  m_fork->setEnabled(canFork);
  show();
}

QString DivergenceBanner::message() const { return m_text->text(); }

}  // namespace dojo::widgets
