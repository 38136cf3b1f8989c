#include "widgets/params/param_panel.h"

#include <QGridLayout>
#include <QScrollArea>
#include <QVBoxLayout>

#include "widgets/params/collapsible_section_widget.h"
#include "widgets/params/param_field_controller.h"

namespace dojo::widgets {
namespace {

// Specs without a group are shown under this name (translated for display).
const char* const kDefaultGroup = QT_TRANSLATE_NOOP("dojo::widgets::ParamPanel", "General");

}  // namespace

ParamPanel::ParamPanel(QWidget* parent) : QWidget(parent) {
  // Sections stack in a scroll area, pushed to the top by a stretch.
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* container = new QWidget(scroll);
  m_sectionLayout = new QVBoxLayout(container);
  m_sectionLayout->setContentsMargins(4, 4, 4, 4);
  m_sectionLayout->addStretch(1);
  scroll->setWidget(container);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);
}

ParamPanel::~ParamPanel() = default;

void ParamPanel::addSection(const QString& key, const QString& title, const core::ParamSet& params) {
  // Replace in place when the key exists, else append before the stretch.
  Section* section = find(key);
  int position = m_sectionLayout->count() - 1;
  if (section) {
    position = m_sectionLayout->indexOf(section->widget);
    delete section->widget;
    section->fields.clear();
  } else {
    m_sections.push_back(std::make_unique<Section>());
    section = m_sections.back().get();
    section->key = key;
  }
  section->title = title;
  section->params = params;
  m_sectionLayout->insertWidget(position, buildSection(*section));
}

CollapsibleSectionWidget* ParamPanel::buildSection(Section& section) {
  section.widget = new CollapsibleSectionWidget(section.title, 0);
  auto* groupsLayout = new QVBoxLayout(section.widget->content());
  groupsLayout->setContentsMargins(0, 0, 0, 6);

  // Groups in order of first appearance, each a grid of field rows (two grid rows per field).
  std::vector<std::string> groupOrder;
  std::map<std::string, QGridLayout*> grids;
  for (const core::ParamSpec& spec : section.params.specs()) {
    const std::string group = spec.group.empty() ? kDefaultGroup : spec.group;
    QGridLayout*& grid = grids[group];
    if (!grid) {
      const QString groupTitle = spec.group.empty() ? tr(kDefaultGroup) : QString::fromStdString(group);
      auto* box = new CollapsibleSectionWidget(groupTitle, 1, section.widget->content());
      grid = new QGridLayout(box->content());
      grid->setContentsMargins(4, 0, 0, 4);
      grid->setHorizontalSpacing(6);
      grid->setVerticalSpacing(2);
      grid->setColumnStretch(ParamFieldController::EditorColumn, 1);
      groupsLayout->addWidget(box);
      groupOrder.push_back(group);
    }
    auto* field =
        new ParamFieldController(spec, section.params.value(spec.key), grid, grid->rowCount(), section.widget);
    field->setLocked(m_trainingActive && spec.when == core::ApplyWhen::Restart);
    section.fields[spec.key] = field;

    // A valid edit updates the section's values, then is reported with the section key and field key.
    const QString sectionKey = section.key, key = QString::fromStdString(spec.key);
    Section* owner = &section;
    connect(field, &ParamFieldController::edited, this,
            [this, owner, sectionKey, key](const core::ParamValue& newValue, const core::ParamValue& oldValue) {
              owner->params.set(key.toStdString(), newValue);
              emit paramEdited(sectionKey, key, newValue, oldValue);
            });
  }
  return section.widget;
}

void ParamPanel::clear() {
  for (auto& section : m_sections) delete section->widget;
  m_sections.clear();
}

QStringList ParamPanel::sectionKeys() const {
  QStringList keys;
  for (const auto& section : m_sections) keys << section->key;
  return keys;
}

QString ParamPanel::sectionTitle(const QString& key) const {
  const Section* s = find(key);
  return s ? s->title : QString();
}

const core::ParamSet* ParamPanel::params(const QString& section) const {
  const Section* s = find(section);
  return s ? &s->params : nullptr;
}

bool ParamPanel::setValue(const QString& section, const QString& key, const core::ParamValue& value) {
  Section* s = find(section);
  if (!s) return false;
  const auto it = s->fields.find(key.toStdString());
  if (it == s->fields.end()) return false;
  try {
    s->params.set(it->first, value);
  } catch (const core::InputError&) {
    return false;
  }
  it->second->setValue(s->params.value(it->first));
  return true;
}

void ParamPanel::resetToDefault(const QString& section, const QString& key) {
  if (ParamFieldController* f = field(section, key)) f->resetToDefault();
}

void ParamPanel::setTrainingActive(bool active) {
  m_trainingActive = active;
  for (const auto& section : m_sections)
    for (const auto& [key, field] : section->fields)
      field->setLocked(active && field->spec().when == core::ApplyWhen::Restart);
}

ParamFieldController* ParamPanel::field(const QString& section, const QString& key) const {
  const Section* s = find(section);
  if (!s) return nullptr;
  const auto it = s->fields.find(key.toStdString());
  return it == s->fields.end() ? nullptr : it->second;
}

CollapsibleSectionWidget* ParamPanel::sectionWidget(const QString& section) const {
  const Section* s = find(section);
  return s ? s->widget : nullptr;
}

ParamPanel::Section* ParamPanel::find(const QString& key) const {
  for (const auto& section : m_sections)
    if (section->key == key) return section.get();
  return nullptr;
}

}  // namespace dojo::widgets
