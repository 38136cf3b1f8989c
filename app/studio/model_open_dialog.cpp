#include "app/studio/model_open_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/app_catalog.h"

namespace dojo::app {

ModelOpenDialog::ModelOpenDialog(const QString& path, const core::PolicyModel& model, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Open model — %1").arg(QFileInfo(path).fileName()));

  // The model's facts: where it came from and what each behaviour observes and does.
  auto* form = new QFormLayout;
  form->addRow(tr("File:"), new QLabel(path, this));
  form->addRow(tr("Trained on:"),
               new QLabel(tr("%1 with %2, step %L3")
                              .arg(QString::fromStdString(model.scene), QString::fromStdString(model.algorithm))
                              .arg(model.step),
                          this));
  for (const core::BehaviourModel& b : model.behaviours)
    form->addRow(
        tr("Behaviour %1:").arg(QString::fromStdString(b.name)),
        new QLabel(tr("observes %1, acts in %2 (%3)%4")
                       .arg(QString::fromStdString(b.observationSpace.describe()),
                            QString::fromStdString(b.actionSpace.describe()), QString::fromStdString(b.actionRule),
                            b.normalization ? tr(", normalizes its observations") : QString()),
                   this));

  // The scene: the model's own first, then every other registered scene.
  m_scenes = new QComboBox(this);
  for (const core::SceneEntry& scene : appCatalog().scenes.entries()) {
    const QString id = QString::fromStdString(scene.id);
    const QString text = QString("%1 (%2)").arg(QString::fromStdString(scene.displayName), id);
    if (scene.id == model.scene)
      m_scenes->insertItem(0, text, id);
    else
      m_scenes->addItem(text, id);
  }
  m_scenes->setCurrentIndex(0);
  m_scenes->setToolTip(tr("The scene to play the model in; its observation and action spaces must be the model's"));
  form->addRow(tr("Scene:"), m_scenes);

  // Play or cancel.
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  buttons->addButton(tr("Play"), QDialogButtonBox::AcceptRole);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

QString ModelOpenDialog::sceneId() const { return m_scenes->currentData().toString(); }

}  // namespace dojo::app
