#include "app/studio/study_steps_to_goal_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace dojo::app {

StepsToGoalPanel::StepsToGoalPanel(QWidget* parent)
    : QWidget(parent),
      m_plot(new widgets::CurvePlotWidget(this)),
      m_window(new QSpinBox(this)),
      m_reduction(new QComboBox(this)),
      m_logY(new QCheckBox(tr("log y"), this)),
      m_message(new QLabel(this)) {
  // Controls row: window, reduction over seeds, log y, export.
  m_window->setRange(1, 100000);
  m_window->setValue(100);
  m_window->setSuffix(tr(" reaches"));
  m_window->setToolTip(tr("Goal reaches per running median"));
  m_reduction->addItem(tr("median over seeds"));
  m_reduction->addItem(tr("mean over seeds"));
  auto* exportButton = new QPushButton(tr("Export…"), this);
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Window"), this));
  controls->addWidget(m_window);
  controls->addWidget(m_reduction);
  controls->addWidget(m_logY);
  controls->addStretch(1);
  controls->addWidget(exportButton);
  m_message->setWordWrap(true);
  m_message->setStyleSheet("color: #555;");
  m_message->hide();
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(m_message);
  layout->addWidget(m_plot, 1);
  m_plot->setPlaceholder(tr("select maze cells to plot their steps to goal"));

  connect(m_window, &QSpinBox::valueChanged, this, [this] { recompute(); });
  connect(m_reduction, &QComboBox::currentIndexChanged, this, [this] { recompute(); });
  connect(m_logY, &QCheckBox::toggled, m_plot, &widgets::CurvePlotWidget::setLogY);
  connect(exportButton, &QPushButton::clicked, m_plot, &widgets::CurvePlotWidget::exportInteractively);
  // Steps to goal span orders of magnitude (thousands while exploring, tens once learned).
  m_logY->setChecked(true);
  recompute();
}

StepsToGoalOptions StepsToGoalPanel::options() const {
  StepsToGoalOptions options;
  options.window = m_window->value();
  options.reduction = m_reduction->currentIndex() == 1 ? widgets::SeedReduction::Mean : widgets::SeedReduction::Median;
  return options;
}

void StepsToGoalPanel::setGroups(const std::vector<StepsToGoalGroup>& groups) {
  m_groups = groups;
  recompute();
}

void StepsToGoalPanel::setWindow(int window) { m_window->setValue(window); }

QString StepsToGoalPanel::messageText() const { return m_message->isVisible() ? m_message->text() : QString(); }

void StepsToGoalPanel::recompute() {
  // A failure names the file; notes (runs without reaches) are listed but do not stop the plot.
  StepsToGoalFigure figure;
  QString error;
  if (!computeStepsToGoal(m_groups, options(), figure, &error)) {
    m_message->setStyleSheet("color: #b00020;");
    m_message->setText(error);
    m_message->show();
    m_plot->setCurves({});
    return;
  }
  m_message->setStyleSheet("color: #555;");
  m_message->setText(figure.notes.join('\n'));
  m_message->setVisible(!figure.notes.isEmpty());
  showStepsToGoal(*m_plot, figure, m_window->value());
}

}  // namespace dojo::app
