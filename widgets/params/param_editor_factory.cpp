#include "widgets/params/param_editor_factory.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QSlider>
#include <QSpinBox>

namespace dojo::widgets {
namespace {

using core::ParamType;
using core::ParamValue;

// Bounds for spin boxes when a spec's range is open.
constexpr double kOpenBound = 1e6;
// Spin boxes size themselves for their widest value; this keeps rows narrow enough for a dock.
constexpr int kSpinMinimumWidth = 56;

QHBoxLayout* tightLayout(QWidget* owner) {
  auto* layout = new QHBoxLayout(owner);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  return layout;
}

QString formatValue(const ParamValue& value) { return QString::fromStdString(core::formatParamValue(value)); }

// Bool: a check box; every toggle is a commit.
class BoolEditor : public ParamEditor {
 public:
  explicit BoolEditor(const core::ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    m_box = new QCheckBox(this);
    tightLayout(this)->addWidget(m_box);
    connect(m_box, &QCheckBox::toggled, this, [this](bool on) {
      if (!m_showing) emit valueEntered(ParamValue(on));
    });
  }
  void showValue(const ParamValue& value) override {
    if (const auto* b = std::get_if<bool>(&value)) {
      m_showing = true;
      m_box->setChecked(*b);
      m_showing = false;
    }
  }
  QWidget* inputWidget() const override { return m_box; }

 private:
  QCheckBox* m_box = nullptr;
};

// Int: a spin box limited to the spec's range (clamped to the int range) and step; values are
// committed on Return, focus loss or arrow steps, not per keystroke.
class IntEditor : public ParamEditor {
 public:
  explicit IntEditor(const core::ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    m_spin = new QSpinBox(this);
    const auto clampToInt = [](double x) { return static_cast<int>(std::clamp(x, double(INT_MIN), double(INT_MAX))); };
    m_spin->setRange(clampToInt(spec.min), clampToInt(spec.max));
    m_spin->setSingleStep(spec.step >= 1.0 ? static_cast<int>(spec.step) : 1);
    m_spin->setKeyboardTracking(false);
    m_spin->setAccelerated(true);
    m_spin->setMinimumWidth(kSpinMinimumWidth);
    tightLayout(this)->addWidget(m_spin, 1);
    connect(m_spin, &QSpinBox::valueChanged, this, [this](int v) {
      if (!m_showing) emit valueEntered(ParamValue(static_cast<long long>(v)));
    });
  }
  void showValue(const ParamValue& value) override {
    if (const auto* i = std::get_if<long long>(&value)) {
      m_showing = true;
      m_spin->setValue(static_cast<int>(std::clamp<long long>(*i, INT_MIN, INT_MAX)));
      m_showing = false;
    }
  }
  QWidget* inputWidget() const override { return m_spin; }

 private:
  QSpinBox* m_spin = nullptr;
};

// Float: a line edit that accepts number characters only (range errors come from validation, so
// the reason can be shown), plus a slider over a finite range, logarithmic on request.
class FloatEditor : public ParamEditor {
 public:
  static constexpr int kSliderSteps = 1000;

  explicit FloatEditor(const core::ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = tightLayout(this);
    m_edit = new QLineEdit(this);
    m_edit->setMinimumWidth(kSpinMinimumWidth);
    m_edit->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[-+0-9.eEinfINF]*")), m_edit));
    layout->addWidget(m_edit, 1);
    connect(m_edit, &QLineEdit::editingFinished, this, [this] { emit textEntered(m_edit->text()); });

    // A slider only where the range is finite (and positive for a log scale).
    m_log = spec.logScale && spec.min > 0.0;
    if (std::isfinite(spec.min) && std::isfinite(spec.max) && spec.max > spec.min) {
      m_slider = new QSlider(Qt::Horizontal, this);
      m_slider->setRange(0, kSliderSteps);
      m_slider->setTracking(false);
      m_slider->setMinimumWidth(60);
      layout->addWidget(m_slider, 1);
      // Dragging previews the value in the text; the release (or a key step) commits it.
      connect(m_slider, &QSlider::sliderMoved, this,
              [this](int position) { m_edit->setText(formatValue(fromSlider(position))); });
      connect(m_slider, &QSlider::valueChanged, this, [this](int position) {
        if (!m_showing) emit valueEntered(ParamValue(fromSlider(position)));
      });
    }
  }
  void showValue(const ParamValue& value) override {
    const auto* d = std::get_if<double>(&value);
    if (!d) return;
    m_showing = true;
    m_edit->setText(formatValue(*d));
    m_edit->setCursorPosition(0);  // long values show their leading digits
    if (m_slider) m_slider->setValue(toSlider(*d));
    m_showing = false;
  }
  QWidget* inputWidget() const override { return m_edit; }

 private:
  // Slider position ↔ value, linear or in log10, rounded so slider values read well.
  double fromSlider(int position) const {
    const double t = static_cast<double>(position) / kSliderSteps;
    const double lo = spec().min, hi = spec().max;
    double v = m_log ? std::pow(10.0, std::log10(lo) + t * (std::log10(hi) - std::log10(lo))) : lo + t * (hi - lo);
    if (!m_log && spec().step > 0.0)
      v = lo + std::round((v - lo) / spec().step) * spec().step;
    else
      v = QString::number(v, 'g', 3).toDouble();
    return std::clamp(v, lo, hi);
  }
  int toSlider(double v) const {
    const double lo = spec().min, hi = spec().max;
    double t = m_log ? (std::log10(std::max(v, lo)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                     : (v - lo) / (hi - lo);
    if (!std::isfinite(t)) t = 0.0;
    return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
  }

  QLineEdit* m_edit = nullptr;
  QSlider* m_slider = nullptr;
  bool m_log = false;
};

// Enum: a combo box listing the choices.
class EnumEditor : public ParamEditor {
 public:
  explicit EnumEditor(const core::ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    m_combo = new QComboBox(this);
    for (const auto& choice : spec.choices) m_combo->addItem(QString::fromStdString(choice));
    tightLayout(this)->addWidget(m_combo, 1);
    connect(m_combo, &QComboBox::currentIndexChanged, this, [this](int index) {
      if (!m_showing && index >= 0) emit valueEntered(ParamValue(m_combo->itemText(index).toStdString()));
    });
  }
  void showValue(const ParamValue& value) override {
    if (const auto* s = std::get_if<std::string>(&value)) {
      m_showing = true;
      m_combo->setCurrentIndex(m_combo->findText(QString::fromStdString(*s)));
      m_showing = false;
    }
  }
  QWidget* inputWidget() const override { return m_combo; }

 private:
  QComboBox* m_combo = nullptr;
};

// Vec3: three spin boxes (x, y, z); a change to any commits all three.
class Vec3Editor : public ParamEditor {
 public:
  explicit Vec3Editor(const core::ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = tightLayout(this);
    // Decimals enough to show the step (3 by default).
    const int decimals = spec.step > 0.0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(spec.step))), 0, 8) : 3;
    for (auto*& spin : m_spins) {
      spin = new QDoubleSpinBox(this);
      spin->setRange(std::max(spec.min, -kOpenBound), std::min(spec.max, kOpenBound));
      spin->setDecimals(std::max(decimals, 1));
      spin->setSingleStep(spec.step > 0.0 ? spec.step : 0.1);
      spin->setKeyboardTracking(false);
      spin->setMinimumWidth(kSpinMinimumWidth);
      layout->addWidget(spin, 1);
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!m_showing)
          emit valueEntered(
              ParamValue(std::array<double, 3>{m_spins[0]->value(), m_spins[1]->value(), m_spins[2]->value()}));
      });
    }
  }
  void showValue(const ParamValue& value) override {
    if (const auto* v = std::get_if<std::array<double, 3>>(&value)) {
      m_showing = true;
      for (int k = 0; k < 3; ++k) m_spins[static_cast<std::size_t>(k)]->setValue((*v)[static_cast<std::size_t>(k)]);
      m_showing = false;
    }
  }
  QWidget* inputWidget() const override { return m_spins[0]->parentWidget(); }

 private:
  std::array<QDoubleSpinBox*, 3> m_spins{};
};

// Lists and strings: a line edit. Lists are reported as text (parsed like YAML by the owner);
// strings are reported as they are.
class TextEditor : public ParamEditor {
 public:
  explicit TextEditor(const core::ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    m_edit = new QLineEdit(this);
    if (spec.type == ParamType::IntList) m_edit->setPlaceholderText(QStringLiteral("[64, 64]"));
    if (spec.type == ParamType::FloatList) m_edit->setPlaceholderText(QStringLiteral("[0.5, 1.0]"));
    tightLayout(this)->addWidget(m_edit, 1);
    connect(m_edit, &QLineEdit::editingFinished, this, [this] {
      if (this->spec().type == ParamType::String)
        emit valueEntered(ParamValue(m_edit->text().toStdString()));
      else
        emit textEntered(m_edit->text());
    });
  }
  void showValue(const ParamValue& value) override {
    m_edit->setText(formatValue(value));
    m_edit->setCursorPosition(0);
  }
  QWidget* inputWidget() const override { return m_edit; }

 private:
  QLineEdit* m_edit = nullptr;
};

}  // namespace

ParamEditor* createParamEditor(const core::ParamSpec& spec, QWidget* parent) {
  ParamEditor* editor = nullptr;
  switch (spec.type) {
    case ParamType::Bool:
      editor = new BoolEditor(spec, parent);
      break;
    case ParamType::Int:
      editor = new IntEditor(spec, parent);
      break;
    case ParamType::Float:
      editor = new FloatEditor(spec, parent);
      break;
    case ParamType::Enum:
      editor = new EnumEditor(spec, parent);
      break;
    case ParamType::Vec3:
      editor = new Vec3Editor(spec, parent);
      break;
    case ParamType::String:
    case ParamType::IntList:
    case ParamType::FloatList:
      editor = new TextEditor(spec, parent);
      break;
  }
  editor->showValue(spec.defaultValue);
  return editor;
}

}  // namespace dojo::widgets
