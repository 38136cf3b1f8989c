#include "widgets/editor/scene_inspector_widget.h"

#include <QLabel>
#include <QVBoxLayout>

#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"
#include "widgets/params/param_field_controller.h"
#include "widgets/params/param_panel.h"

namespace dojo::widgets {

namespace {

// The main section's key for an item kind.
QString sectionFor(SceneItem::Kind kind) {
  switch (kind) {
    case SceneItem::Kind::Body:
      return SceneInspectorWidget::kBodySection;
    case SceneItem::Kind::Robot:
      return SceneInspectorWidget::kRobotSection;
    case SceneItem::Kind::Marker:
      return SceneInspectorWidget::kMarkerSection;
    case SceneItem::Kind::None:
      break;
  }
  return {};
}

// The display title of a section key.
QString sectionTitle(const QString& key) {
  if (key == SceneInspectorWidget::kBodySection) return SceneInspectorWidget::tr("Body");
  if (key == SceneInspectorWidget::kRobotSection) return SceneInspectorWidget::tr("Robot");
  if (key == SceneInspectorWidget::kRobotParamsSection) return SceneInspectorWidget::tr("Robot parameters");
  if (key == SceneInspectorWidget::kMarkerSection) return SceneInspectorWidget::tr("Marker");
  return key;
}

// True when the panel's section holds exactly these keys (then values can be updated in place).
bool sameKeys(const ParamPanel& panel, const QString& section, const core::ParamSet& params) {
  const core::ParamSet* shown = panel.params(section);
  return shown && shown->keys() == params.keys();
}

}  // namespace

SceneInspectorWidget::SceneInspectorWidget(SceneDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_panel(new ParamPanel(this)), m_title(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  m_title->setContentsMargins(6, 4, 6, 4);
  m_title->setTextFormat(Qt::PlainText);
  layout->addWidget(m_title);
  layout->addWidget(m_panel, 1);
  connect(document, &SceneDocument::selectionChanged, this, &SceneInspectorWidget::refresh);
  connect(m_panel, &ParamPanel::paramEdited, this, &SceneInspectorWidget::onParamEdited);
  refresh();
}

void SceneInspectorWidget::setReadOnly(bool readOnly) {
  m_readOnly = readOnly;
  m_panel->setTrainingActive(readOnly);
}

void SceneInspectorWidget::refresh() {
  const SceneItem item = m_document->selection();
  const sim::SceneDescription& scene = m_document->scene();
  const QString section = sectionFor(item.kind);
  const core::ParamSet props = sceneItemProperties(scene, item);
  const core::ParamSet robotParams = sceneRobotParams(scene, item);
  // Same item, same fields: update the values in place so that the field being typed in survives.
  if (item.valid() && item == m_shown && sameKeys(*m_panel, section, props) &&
      (item.kind != SceneItem::Kind::Robot || sameKeys(*m_panel, kRobotParamsSection, robotParams))) {
    for (const std::string& key : props.keys())
      m_panel->setValue(section, QString::fromStdString(key), props.value(key));
    for (const std::string& key : robotParams.keys())
      m_panel->setValue(kRobotParamsSection, QString::fromStdString(key), robotParams.value(key));
    m_title->setText(QString::fromStdString(sceneItemName(scene, item)) + "  (" + sectionTitle(section).toLower() +
                     ")");
    return;
  }
  // Otherwise build the form anew, later when the panel itself is emitting (its editor would go away under it).
  if (m_inEdit)
    QMetaObject::invokeMethod(this, &SceneInspectorWidget::rebuild, Qt::QueuedConnection);
  else
    rebuild();
}

void SceneInspectorWidget::rebuild() {
  const SceneItem item = m_document->selection();
  const sim::SceneDescription& scene = m_document->scene();
  m_shown = item;
  m_panel->clear();
  if (!item.valid()) {
    m_title->setText(tr("Nothing selected: click an item in the view or the tree, or add one from the palette."));
    m_title->setWordWrap(true);
    return;
  }
  m_title->setWordWrap(false);
  const QString section = sectionFor(item.kind);
  m_title->setText(QString::fromStdString(sceneItemName(scene, item)) + "  (" + sectionTitle(section).toLower() + ")");
  m_panel->addSection(section, sectionTitle(section), sceneItemProperties(scene, item));
  if (item.kind == SceneItem::Kind::Robot)
    m_panel->addSection(kRobotParamsSection, sectionTitle(kRobotParamsSection), sceneRobotParams(scene, item));
  m_panel->setTrainingActive(m_readOnly);
  // The live / restart badges are about training runs; a scene edit always applies to the next run.
  for (const QString& sectionKey : m_panel->sectionKeys())
    for (const std::string& key : m_panel->params(sectionKey)->keys())
      if (ParamFieldController* field = m_panel->field(sectionKey, QString::fromStdString(key)))
        field->markLabel()->hide();
}

void SceneInspectorWidget::onParamEdited(const QString& section, const QString& key, const core::ParamValue& newValue,
                                         const core::ParamValue& oldValue) {
  const SceneItem item = m_shown;
  if (!item.valid() || m_readOnly) return;
  const std::string sceneKey = (section == kRobotParamsSection ? "params." : "") + key.toStdString();
  m_inEdit = true;
  try {
    m_document->push(new SetPropertyCommand(m_document, item, sceneKey, newValue));
  } catch (const core::InputError& e) {
    m_panel->setValue(section, key, oldValue);
    emit editRefused(key + ": " + QString::fromStdString(e.message()));
  }
  m_inEdit = false;
}

}  // namespace dojo::widgets
