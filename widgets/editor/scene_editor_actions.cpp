// SceneEditorWidget: the toolbar — file actions, undo/redo, the palette, snapping and Simulate.
#include <cmath>

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "core/sim/robot_builder.h"
#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_editor_widget.h"
#include "widgets/editor/scene_placement.h"
#include "widgets/editor/scene_simulate_controller.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::widgets {

namespace {
constexpr const char* kFileFilter = "Scene files (*.yaml *.yml);;All files (*)";
}  // namespace

void SceneEditorWidget::buildToolBar() {
  m_toolBar = new QToolBar(tr("Scene editor"), this);
  m_toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  auto add = [this](const QString& name, const QString& text, const QKeySequence& key, auto slot) {
    QAction* a = m_toolBar->addAction(text);
    a->setObjectName(name);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(a, &QAction::triggered, this, slot);
    m_actions[name] = a;
    return a;
  };
  // File.
  add("new", tr("New"), QKeySequence::New, [this] { newFile(); });
  add("open", tr("Open..."), QKeySequence::Open, [this] { openDialog(); });
  add("save", tr("Save"), QKeySequence::Save, [this] { saveFile(); });
  add("saveAs", tr("Save as..."), QKeySequence::SaveAs, [this] { saveFileAs(); });
  add("revert", tr("Revert"), QKeySequence(), [this] { revertFile(); });
  m_toolBar->addSeparator();

  // Undo and redo come from the stack (their text names the edit).
  QUndoStack* stack = m_document->undoStack();
  for (auto [name, a] : {std::pair{"undo", stack->createUndoAction(this, tr("Undo"))},
                         std::pair{"redo", stack->createRedoAction(this, tr("Redo"))}}) {
    a->setObjectName(name);
    a->setShortcut(QString(name) == "undo" ? QKeySequence::Undo : QKeySequence::Redo);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    // A fixed label (the toolbar would jump with every edit); the edit's name goes in the tooltip.
    const QString label = a->text().section(' ', 0, 0);
    const auto relabel = [a, label](const QString& edit) {
      a->setText(label);
      a->setToolTip(edit.isEmpty() ? label : label + " " + edit);
    };
    connect(stack, QString(name) == "undo" ? &QUndoStack::undoTextChanged : &QUndoStack::redoTextChanged, a, relabel);
    relabel({});
    m_toolBar->addAction(a);
    m_actions[name] = a;
  }
  m_toolBar->addSeparator();
  buildPalette();
  m_toolBar->addSeparator();
  add("duplicate", tr("Duplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), [this] { duplicateSelection(); });
  add("delete", tr("Delete"), QKeySequence::Delete, [this] { deleteSelection(); });
  m_toolBar->addSeparator();

  // Snap step for dragging (Shift while dragging turns it off).
  m_toolBar->addWidget(new QLabel(tr(" Snap ")));
  m_snap = new QComboBox;
  m_snap->setObjectName("snapStep");
  for (auto [label, step] : {std::pair{"off", 0.0}, {"1 cm", 0.01}, {"5 cm", 0.05}, {"10 cm", 0.1}, {"25 cm", 0.25}})
    m_snap->addItem(tr(label), step);
  m_snap->setCurrentIndex(2);
  m_snap->setToolTip(tr("Grid step for dragging; rotation snaps to 15°. Hold Shift to drag freely."));
  connect(m_snap, &QComboBox::currentIndexChanged, this,
          [this] { m_viewport->setSnapStep(static_cast<float>(m_snap->currentData().toDouble())); });
  m_viewport->setSnapStep(0.05f);
  m_toolBar->addWidget(m_snap);
  m_toolBar->addSeparator();
  add("simulate", tr("Simulate"), QKeySequence(), [this] {
    startSimulation();
  })->setToolTip(tr("Run physics without learning for 2 s so objects settle, then keep or reset the poses."));
}

void SceneEditorWidget::buildPalette() {
  // One action per shape and marker kind, and a menu with one entry per robot builder.
  auto entry = [this](PaletteKind kind, const QString& text, const std::string& builder) {
    auto* a = new QAction(text, this);
    a->setObjectName(builder.empty() ? "add" + text.simplified().remove(' ')
                                     : "addRobot_" + QString::fromStdString(builder));
    connect(a, &QAction::triggered, this, [this, kind, builder] { addItem(kind, builder); });
    m_palette.push_back({{kind, builder}, a});
    return a;
  };
  for (auto [kind, text] : {std::pair{PaletteKind::Box, tr("Box")},
                            {PaletteKind::Sphere, tr("Sphere")},
                            {PaletteKind::Cylinder, tr("Cylinder")},
                            {PaletteKind::Capsule, tr("Capsule")},
                            {PaletteKind::Marker, tr("Marker")},
                            {PaletteKind::SpawnArea, tr("Spawn area")}})
    m_toolBar->addAction(entry(kind, text, {}));
  auto* robots = new QMenu(this);
  for (const sim::RobotBuilderEntry& builder : sim::robotBuilderRegistry().entries()) {
    QAction* a = entry(PaletteKind::Robot, QString::fromStdString(builder.displayName), builder.id);
    a->setToolTip(QString::fromStdString(builder.description));
    robots->addAction(a);
  }
  auto* button = new QToolButton;
  button->setText(tr("Robot"));
  button->setMenu(robots);
  button->setPopupMode(QToolButton::InstantPopup);
  m_toolBar->addWidget(button);
}

QAction* SceneEditorWidget::paletteAction(PaletteKind kind, const std::string& builder) const {
  for (const auto& [key, a] : m_palette)
    if (key.first == kind && (kind != PaletteKind::Robot || key.second == builder)) return a;
  return nullptr;
}

QAction* SceneEditorWidget::action(const QString& name) const {
  const auto it = m_actions.find(name);
  return it == m_actions.end() ? nullptr : it->second;
}

void SceneEditorWidget::updateActions() {
  // Edits need an unlocked editor and no Simulate run; item actions need a selection.
  const bool editable = !m_readOnly && !m_simulate->isActive();
  const bool selected = m_document->selection().valid();
  for (const char* name : {"new", "open", "revert", "simulate"}) m_actions[name]->setEnabled(editable);
  m_actions["save"]->setEnabled(!m_simulate->isActive());
  m_actions["saveAs"]->setEnabled(!m_simulate->isActive());
  m_actions["duplicate"]->setEnabled(editable && selected);
  m_actions["delete"]->setEnabled(editable && selected);
  if (!editable)
    m_actions["undo"]->setEnabled(false), m_actions["redo"]->setEnabled(false);
  else
    m_actions["undo"]->setEnabled(m_document->undoStack()->canUndo()),
        m_actions["redo"]->setEnabled(m_document->undoStack()->canRedo());
  for (const auto& entry : m_palette) entry.second->setEnabled(editable);
  if (m_snap) m_snap->setEnabled(editable);
}

bool SceneEditorWidget::addItem(PaletteKind kind, const std::string& builder) {
  if (m_readOnly || m_simulate->isActive()) return false;
  // In front of the camera: its target, snapped to the grid, on whatever static box is below.
  Eigen::Vector3f at = m_viewport->camera().target();
  const float step = static_cast<float>(m_snap ? m_snap->currentData().toDouble() : 0.0);
  if (step > 0.0f) at = (at / step).array().round().matrix() * step;
  try {
    // Beside whatever is already there, on the grid (or every 5 cm with snapping off).
    const Eigen::Vector3f spot = freeSpotNear(m_document->scene(), kind, builder, at, step > 0.0f ? step : 0.05f);
    m_document->push(new AddItemCommand(m_document, kind, spot, builder, spot.z()));
  } catch (const core::InputError& e) {
    showStatus(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

void SceneEditorWidget::duplicateSelection() {
  if (m_document->selection().valid()) m_document->push(new DuplicateItemCommand(m_document, m_document->selection()));
}

void SceneEditorWidget::deleteSelection() {
  if (m_document->selection().valid()) m_document->push(new DeleteItemCommand(m_document, m_document->selection()));
}

void SceneEditorWidget::newFile() {
  if (!confirmClose()) return;
  m_resetView = true;
  m_document->newScene();
}

void SceneEditorWidget::openDialog() {
  if (!confirmClose()) return;
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open scene"), QFileInfo(currentFile()).path(), kFileFilter);
  QString error;
  if (!path.isEmpty() && !openFile(path, &error)) QMessageBox::warning(this, tr("Cannot open scene"), error);
}

bool SceneEditorWidget::saveFile() {
  if (currentFile().isEmpty()) return saveFileAs();
  QString error;
  if (!m_document->save(&error)) {
    showStatus(error);
    return false;
  }
  showStatus(tr("Saved %1").arg(currentFile()));
  emit saved(currentFile());
  return true;
}

bool SceneEditorWidget::saveFileAs() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save scene as"), currentFile(), kFileFilter);
  if (path.isEmpty()) return false;
  QString error;
  if (!m_document->saveAs(path, &error)) {
    showStatus(error);
    return false;
  }
  emit saved(path);
  return true;
}

void SceneEditorWidget::revertFile() {
  if (m_document->isDirty() &&
      QMessageBox::question(this, tr("Revert"), tr("Drop every unsaved edit of %1?").arg(m_document->displayName())) !=
          QMessageBox::Yes)
    return;
  QString error;
  if (!m_document->revert(&error)) showStatus(error);
}

bool SceneEditorWidget::confirmClose() {
  if (!m_document->isDirty()) return true;
  const auto answer =
      QMessageBox::question(this, tr("Unsaved scene"), tr("Save the changes to %1?").arg(m_document->displayName()),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return saveFile();
  if (answer == QMessageBox::Discard) m_document->discardAutosave();
  return answer == QMessageBox::Discard;
}

bool SceneEditorWidget::offerAutosaveRecovery() {
  const auto found = SceneDocument::findAutosave(m_document->autosaveDir());
  if (!found) return false;
  const QString original = found->originalFile.isEmpty() ? tr("an untitled scene") : found->originalFile;
  const auto answer = QMessageBox::question(
      this, tr("Recover scene"),
      tr("Unsaved edits of %1 from %2 were found. Restore them?").arg(original, found->written.toString()),
      QMessageBox::Yes | QMessageBox::Discard);
  if (answer != QMessageBox::Yes) {
    SceneDocument::removeAutosave(*found);
    return false;
  }
  m_resetView = true;
  QString error;
  if (!m_document->recoverAutosave(*found, &error)) {
    showStatus(error);
    return false;
  }
  return true;
}

void SceneEditorWidget::startSimulation() {
  QString error;
  if (!m_simulate->start(&error)) {
    showStatus(tr("Cannot simulate: %1").arg(error));
    return;
  }
  m_simulateLabel->setText(tr("Simulating 2 s of physics (no learning)..."));
  m_simulateBar->show();
  updateActions();
}

}  // namespace dojo::widgets
