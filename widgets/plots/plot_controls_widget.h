#pragma once

#include <QWidget>

#include "widgets/plots/plot_settings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSlider;

namespace dojo::widgets {

/// A row of controls editing PlotSettings: smoothing slider + spin box, x-axis mode, log-y toggle.
class PlotControlsWidget : public QWidget {
  Q_OBJECT

 public:
  /// Creates the controls showing default settings.
  explicit PlotControlsWidget(QWidget* parent = nullptr);

  /// The settings currently shown.
  PlotSettings settings() const { return m_settings; }
  /// Shows new settings without emitting settingsEdited.
  void setSettings(const PlotSettings& settings);

  /// The smoothing slider (0..999 ↦ weight 0..0.999), exposed for tests.
  QSlider* smoothingSlider() const { return m_slider; }
  /// The x-axis mode selector, exposed for tests.
  QComboBox* xModeCombo() const { return m_xMode; }
  /// The log-scale toggle, exposed for tests.
  QCheckBox* logCheck() const { return m_log; }

 signals:
  /// The user changed a control; carries the complete new settings.
  void settingsEdited(const dojo::widgets::PlotSettings& settings);

 private:
  void showSettings();
  void commit(const PlotSettings& settings);

  PlotSettings m_settings;
  QSlider* m_slider = nullptr;
  QDoubleSpinBox* m_spin = nullptr;
  QComboBox* m_xMode = nullptr;
  QCheckBox* m_log = nullptr;
  bool m_updating = false;
};

}  // namespace dojo::widgets
