#include "app/studio/new_session_dialog.h"
#include "core/base/resource_dir.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "app/app_catalog.h"
#include "core/base/input_error.h"
#include "core/rl/common/algorithm.h"

namespace dojo::app {

core::RunConfig presetConfig(const std::string& sceneId, const std::string& algorithmId) {
  core::RunConfigSources sources;
  sources.sceneId = sceneId;
  sources.algorithmId = algorithmId;
  sources.presetDir = (core::resourceDir() / "configs").string();
  return core::resolveRunConfig(appCatalog(), sources);
}

NewSessionDialog::NewSessionDialog(const QString& sceneId, const QString& algorithmId, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("New session"));
  m_scenes = new QComboBox(this);
  m_algorithms = new QComboBox(this);
  m_description = new QLabel(this);
  m_description->setWordWrap(true);
  m_description->setMinimumWidth(360);

  // Every registered scene, by display name.
  for (const core::SceneEntry& scene : appCatalog().scenes.entries())
    m_scenes->addItem(QString::fromStdString(scene.displayName), QString::fromStdString(scene.id));
  const int sceneIndex = m_scenes->findData(sceneId);
  if (sceneIndex >= 0) m_scenes->setCurrentIndex(sceneIndex);
  connect(m_scenes, &QComboBox::currentIndexChanged, this, [this] { fillAlgorithms({}); });
  fillAlgorithms(algorithmId);

  auto* form = new QFormLayout;
  form->addRow(tr("Scene"), m_scenes);
  form->addRow(tr("Algorithm"), m_algorithms);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_description);
  layout->addWidget(buttons);
}

void NewSessionDialog::fillAlgorithms(const QString& preferred) {
  // Only algorithms whose config resolves for this scene (spaces they can act in) are offered.
  m_algorithms->clear();
  const std::string sceneId = m_scenes->currentData().toString().toStdString();
  const core::SceneEntry* scene = appCatalog().scenes.findOrNull(sceneId);
  if (!scene) return;
  for (const rl::AlgorithmEntry& algorithm : appCatalog().algorithms.entries()) {
    try {
      presetConfig(sceneId, algorithm.id);
    } catch (const std::exception&) {
      continue;
    }
    m_algorithms->addItem(QString::fromStdString(algorithm.displayName), QString::fromStdString(algorithm.id));
  }
  // The preferred algorithm, else the scene's default.
  int index = m_algorithms->findData(preferred);
  if (index < 0) index = m_algorithms->findData(QString::fromStdString(scene->defaultAlgorithm));
  if (index >= 0) m_algorithms->setCurrentIndex(index);
  m_description->setText(QString::fromStdString(scene->description));
}

std::optional<core::RunConfig> NewSessionDialog::config() const {
  if (m_scenes->currentIndex() < 0 || m_algorithms->currentIndex() < 0) return std::nullopt;
  return presetConfig(m_scenes->currentData().toString().toStdString(),
                      m_algorithms->currentData().toString().toStdString());
}

}  // namespace dojo::app
