#include "widgets/plots/plot_controls_widget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace dojo::widgets {

namespace {
// Slider resolution: one tick is 0.001 of smoothing weight.
constexpr int kSliderTicks = 1000;
}  // namespace

PlotControlsWidget::PlotControlsWidget(QWidget* parent) : QWidget(parent) {
  // Smoothing: a slider for dragging and a spin box for exact values, kept in sync.
  m_slider = new QSlider(Qt::Horizontal, this);
  m_slider->setRange(0, static_cast<int>(std::lround(kMaxSmoothing * kSliderTicks)));
  m_slider->setToolTip(tr("Debiased exponential moving average weight (TensorBoard smoothing); 0 = raw"));
  m_slider->setMinimumWidth(120);
  m_spin = new QDoubleSpinBox(this);
  m_spin->setRange(0.0, kMaxSmoothing);
  m_spin->setDecimals(3);
  m_spin->setSingleStep(0.01);
  m_spin->setToolTip(m_slider->toolTip());

  m_xMode = new QComboBox(this);
  for (XAxisMode mode : {XAxisMode::Steps, XAxisMode::Episodes, XAxisMode::WallTime})
    m_xMode->addItem(xAxisModeTitle(mode), static_cast<int>(mode));
  m_xMode->setToolTip(tr("Unit of the horizontal axis"));

  m_log = new QCheckBox(tr("Log y"), this);
  m_log->setToolTip(tr("Logarithmic vertical axis; values ≤ 0 are not drawn"));

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(new QLabel(tr("Smoothing"), this));
  layout->addWidget(m_slider, 1);
  layout->addWidget(m_spin);
  layout->addSpacing(12);
  layout->addWidget(new QLabel(tr("X axis"), this));
  layout->addWidget(m_xMode);
  layout->addSpacing(12);
  layout->addWidget(m_log);

  // Every control edit produces a full settings value.
  connect(m_slider, &QSlider::valueChanged, this, [this](int ticks) {
    PlotSettings s = m_settings;
    s.smoothing = static_cast<double>(ticks) / kSliderTicks;
    commit(s);
  });
  connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double value) {
    PlotSettings s = m_settings;
    s.smoothing = value;
    commit(s);
  });
  connect(m_xMode, &QComboBox::currentIndexChanged, this, [this](int) {
    PlotSettings s = m_settings;
    s.xMode = static_cast<XAxisMode>(m_xMode->currentData().toInt());
    commit(s);
  });
  connect(m_log, &QCheckBox::toggled, this, [this](bool on) {
    PlotSettings s = m_settings;
    s.logY = on;
    commit(s);
  });
  showSettings();
}

void PlotControlsWidget::setSettings(const PlotSettings& settings) {
  m_settings = settings;
  m_settings.smoothing = std::clamp(settings.smoothing, 0.0, kMaxSmoothing);
  showSettings();
}

void PlotControlsWidget::showSettings() {
  // Reflect m_settings in the controls without echoing edits back.
  m_updating = true;
  const QSignalBlocker b1(m_slider), b2(m_spin), b3(m_xMode), b4(m_log);
  m_slider->setValue(static_cast<int>(std::lround(m_settings.smoothing * kSliderTicks)));
  m_spin->setValue(m_settings.smoothing);
  m_xMode->setCurrentIndex(m_xMode->findData(static_cast<int>(m_settings.xMode)));
  m_log->setChecked(m_settings.logY);
  m_updating = false;
}

void PlotControlsWidget::commit(const PlotSettings& settings) {
  if (m_updating || settings == m_settings) return;
  setSettings(settings);
  emit settingsEdited(m_settings);
}

}  // namespace dojo::widgets
