#include "widgets/editor/scene_commands.h"

#include "widgets/editor/scene_document.h"

namespace dojo::widgets {

namespace {
QString itemLabel(const sim::SceneDescription& scene, const SceneItem& item) {
  return QString::fromStdString(sceneItemName(scene, item));
}
}  // namespace

SceneEditCommand::SceneEditCommand(SceneDocument* document, const QString& text)
    : QUndoCommand(text),
      m_document(document),
      m_before(document->scene()),
      m_selectionBefore(document->selection()),
      m_after(document->scene()),
      m_selectionAfter(document->selection()) {}

void SceneEditCommand::undo() { m_document->setScene(m_before, m_selectionBefore); }

void SceneEditCommand::redo() { m_document->setScene(m_after, m_selectionAfter); }

ReplaceSceneCommand::ReplaceSceneCommand(SceneDocument* document, const QString& text,
                                         const sim::SceneDescription& scene)
    : SceneEditCommand(document, text) {
  m_after = scene;
  m_selectionAfter = {};
}

AddItemCommand::AddItemCommand(SceneDocument* document, PaletteKind kind, const Eigen::Vector3f& position,
                               const std::string& builder, float groundZ)
    : SceneEditCommand(document, QObject::tr("Add")) {
  m_selectionAfter = addPaletteItem(m_after, kind, position, builder, groundZ);
  setText(QObject::tr("Add %1").arg(itemLabel(m_after, m_selectionAfter)));
}

DeleteItemCommand::DeleteItemCommand(SceneDocument* document, const SceneItem& item)
    : SceneEditCommand(document, QObject::tr("Delete %1").arg(itemLabel(document->scene(), item))) {
  deleteSceneItem(m_after, item);
  m_selectionAfter = {};
}

DuplicateItemCommand::DuplicateItemCommand(SceneDocument* document, const SceneItem& item)
    : SceneEditCommand(document, QObject::tr("Duplicate %1").arg(itemLabel(document->scene(), item))) {
  m_selectionAfter = duplicateSceneItem(m_after, item);
}

RenameItemCommand::RenameItemCommand(SceneDocument* document, const SceneItem& item, const std::string& name)
    : SceneEditCommand(document, QObject::tr("Rename %1").arg(itemLabel(document->scene(), item))) {
  renameSceneItem(m_after, item, name);
  m_selectionAfter = item;
}

SetPropertyCommand::SetPropertyCommand(SceneDocument* document, const SceneItem& item, const std::string& key,
                                       const core::ParamValue& value)
    : SceneEditCommand(
          document, QObject::tr("Set %1 of %2").arg(QString::fromStdString(key), itemLabel(document->scene(), item))),
      m_item(item),
      m_key(key) {
  setSceneItemProperty(m_after, item, key, value);
  m_selectionAfter = item;
}

bool SetPropertyCommand::mergeWith(const QUndoCommand* other) {
  // Typing 0.1, 0.12, 0.125 into one field is one step; renames change identity and never merge.
  const auto* next = dynamic_cast<const SetPropertyCommand*>(other);
  if (!next || !(next->m_item == m_item) || next->m_key != m_key || m_key == "name") return false;
  m_after = next->m_after;
  m_selectionAfter = next->m_selectionAfter;
  return true;
}

MoveItemCommand::MoveItemCommand(SceneDocument* document, const SceneItem& item, const core::Pose& pose)
    : SceneEditCommand(document, QObject::tr("Move %1").arg(itemLabel(document->scene(), item))) {
  setSceneItemPose(m_after, item, pose);
  m_selectionAfter = item;
}

KeepSimulatedPosesCommand::KeepSimulatedPosesCommand(SceneDocument* document, const std::vector<core::Pose>& bodyPoses)
    : SceneEditCommand(document, QObject::tr("Keep simulated poses")) {
  for (std::size_t i = 0; i < bodyPoses.size() && i < m_after.bodies.size(); ++i)
    if (m_after.bodies[i].mass > 0.0f) m_after.bodies[i].pose = bodyPoses[i];
}

}  // namespace dojo::widgets
