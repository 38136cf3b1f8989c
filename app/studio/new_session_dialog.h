#pragma once
// NewSessionDialog: picks a scene and an algorithm that can act in it, and resolves their config.

#include <optional>

#include <QDialog>

#include "core/train/run_config.h"

class QComboBox;
class QLabel;

namespace dojo::app {

/// Two combos filled from the scene and algorithm registries; the algorithm combo lists only the
/// algorithms whose config resolves for the chosen scene (its preset when there is one).
class NewSessionDialog : public QDialog {
  Q_OBJECT

 public:
  /// Preselects `sceneId` and `algorithmId` when they are registered.
  NewSessionDialog(const QString& sceneId, const QString& algorithmId, QWidget* parent = nullptr);

  /// The scene combo (ids as item data), for tests.
  QComboBox* sceneCombo() const { return m_scenes; }
  /// The algorithm combo (ids as item data), for tests.
  QComboBox* algorithmCombo() const { return m_algorithms; }
  /// The config of the chosen pair, resolved with its preset; nothing when none is chosen.
  std::optional<core::RunConfig> config() const;

 private:
  void fillAlgorithms(const QString& preferred);

  QComboBox* m_scenes = nullptr;
  QComboBox* m_algorithms = nullptr;
  QLabel* m_description = nullptr;
};

/// Resolves the run config of a scene and an algorithm (empty: the scene's default) from the
/// built-in presets; throws core::InputError when the pair is not compatible.
core::RunConfig presetConfig(const std::string& sceneId, const std::string& algorithmId);

}  // namespace dojo::app
