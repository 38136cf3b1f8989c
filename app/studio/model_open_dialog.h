#pragma once
// ModelOpenDialog: what a model file holds (algorithm, training step, scene, each behaviour's
// spaces) and the scene to play it in, the one it was trained on by default.

#include <QDialog>

#include "core/train/policy_model.h"

class QComboBox;

namespace dojo::app {

/// Shows `model` (read from `path`) and offers every registered scene, the model's own first.
class ModelOpenDialog : public QDialog {
  Q_OBJECT

 public:
  ModelOpenDialog(const QString& path, const core::PolicyModel& model, QWidget* parent = nullptr);
  /// The chosen scene id.
  QString sceneId() const;
  /// The scene combo (tests pick a scene through it).
  QComboBox* sceneCombo() const { return m_scenes; }

 private:
  QComboBox* m_scenes = nullptr;
};

}  // namespace dojo::app
