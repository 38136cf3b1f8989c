#pragma once
// The scene editor's undo commands. Each one keeps the scene before and after its edit (scenes
// are small), so undo and redo are exact; the edit itself is one of the plain functions of
// scene_edits.h, run in the constructor (which throws InputError for an invalid edit, before
// anything is pushed).

#include <vector>

#include <QUndoCommand>

#include "widgets/editor/scene_edits.h"

namespace dojo::widgets {

class SceneDocument;

/// Base of every edit: swaps the document between the scene before and after, with the selection of each.
class SceneEditCommand : public QUndoCommand {
 public:
  /// Captures the document's current scene and selection as "before" (and, until edited, "after").
  SceneEditCommand(SceneDocument* document, const QString& text);
  /// Restores the scene and selection from before the edit.
  void undo() override;
  /// Applies the edit.
  void redo() override;

 protected:
  SceneDocument* m_document;
  sim::SceneDescription m_before;
  SceneItem m_selectionBefore;
  sim::SceneDescription m_after;
  SceneItem m_selectionAfter;
};

/// Replaces the whole scene (autosave recovery).
class ReplaceSceneCommand : public SceneEditCommand {
 public:
  ReplaceSceneCommand(SceneDocument* document, const QString& text, const sim::SceneDescription& scene);
};

/// Adds a palette item and selects it.
class AddItemCommand : public SceneEditCommand {
 public:
  /// `position`: where on the ground (x, y), `groundZ` its height, `builder` for robots.
  AddItemCommand(SceneDocument* document, PaletteKind kind, const Eigen::Vector3f& position,
                 const std::string& builder = {}, float groundZ = 0.0f);
};

/// Deletes an item.
class DeleteItemCommand : public SceneEditCommand {
 public:
  DeleteItemCommand(SceneDocument* document, const SceneItem& item);
};

/// Duplicates an item next to itself and selects the copy.
class DuplicateItemCommand : public SceneEditCommand {
 public:
  DuplicateItemCommand(SceneDocument* document, const SceneItem& item);
};

/// Renames an item (throws InputError for an empty or taken name).
class RenameItemCommand : public SceneEditCommand {
 public:
  RenameItemCommand(SceneDocument* document, const SceneItem& item, const std::string& name);
};

/// Sets one inspector property; consecutive edits of the same item and key merge into one step.
class SetPropertyCommand : public SceneEditCommand {
 public:
  SetPropertyCommand(SceneDocument* document, const SceneItem& item, const std::string& key,
                     const core::ParamValue& value);
  /// Shared by every SetPropertyCommand.
  int id() const override { return 1; }
  /// Takes the other's result when it edits the same item and key.
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SceneItem m_item;
  std::string m_key;
};

/// Moves an item to a pose (a viewport drag).
class MoveItemCommand : public SceneEditCommand {
 public:
  MoveItemCommand(SceneDocument* document, const SceneItem& item, const core::Pose& pose);
};

/// Keeps the poses a "Simulate" run settled the bodies into (one pose per body, in body order).
class KeepSimulatedPosesCommand : public SceneEditCommand {
 public:
  KeepSimulatedPosesCommand(SceneDocument* document, const std::vector<core::Pose>& bodyPoses);
};

}  // namespace dojo::widgets
