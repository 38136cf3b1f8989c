// SceneEditorWidget: layout and the sync between document, view, tree, inspector and warnings.
#include "widgets/editor/scene_editor_widget.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "widgets/editor/scene_commands.h"
#include "widgets/editor/scene_document.h"
#include "widgets/editor/scene_inspector_widget.h"
#include "widgets/editor/scene_simulate_controller.h"
#include "widgets/editor/scene_tree_widget.h"
#include "widgets/viewport/viewport_widget.h"

namespace dojo::widgets {

SceneEditorWidget::SceneEditorWidget(QWidget* parent)
    : QWidget(parent),
      m_document(new SceneDocument(this)),
      m_simulate(new SceneSimulateController(m_document, this)),
      m_tree(new SceneTreeWidget(m_document)),
      m_viewport(new ViewportWidget),
      m_inspector(new SceneInspectorWidget(m_document)),
      m_warnings(new QListWidget),
      m_status(new QLabel) {
  // Tree | view | inspector over the warnings, with the toolbar on top.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  buildToolBar();
  layout->addWidget(m_toolBar);

  // The bar that offers keep / reset after a Simulate run.
  m_simulateBar = new QWidget;
  auto* simLayout = new QHBoxLayout(m_simulateBar);
  simLayout->setContentsMargins(6, 2, 6, 2);
  m_simulateLabel = new QLabel(tr("Simulating..."));
  auto* keep = new QPushButton(tr("Keep poses"));
  auto* reset = new QPushButton(tr("Reset"));
  keep->setObjectName("keepPoses");
  reset->setObjectName("resetPoses");
  simLayout->addWidget(m_simulateLabel, 1);
  simLayout->addWidget(keep);
  simLayout->addWidget(reset);
  m_simulateBar->hide();
  layout->addWidget(m_simulateBar);

  auto* vertical = new QSplitter(Qt::Vertical);
  auto* horizontal = new QSplitter(Qt::Horizontal);
  horizontal->addWidget(m_tree);
  horizontal->addWidget(m_viewport);
  horizontal->addWidget(m_inspector);
  horizontal->setStretchFactor(0, 0);
  horizontal->setStretchFactor(1, 1);
  horizontal->setStretchFactor(2, 0);
  horizontal->setSizes({270, 680, 330});
  vertical->addWidget(horizontal);
  vertical->addWidget(m_warnings);
  vertical->setStretchFactor(0, 1);
  vertical->setSizes({640, 90});
  layout->addWidget(vertical, 1);
  m_status->setContentsMargins(6, 0, 6, 2);
  layout->addWidget(m_status);
  m_viewport->setEditMode(true);

  // Document → views.
  connect(m_document, &SceneDocument::changed, this, &SceneEditorWidget::onSceneChanged);
  connect(m_document, &SceneDocument::selectionChanged, this, &SceneEditorWidget::onSelectionChanged);
  connect(m_document, &SceneDocument::titleChanged, this, &SceneEditorWidget::titleChanged);
  connect(m_tree, &SceneTreeWidget::editRefused, this, &SceneEditorWidget::showStatus);
  connect(m_inspector, &SceneInspectorWidget::editRefused, this, &SceneEditorWidget::showStatus);

  // View → document: a click selects, a finished drag is one Move command.
  connect(m_viewport, &ViewportWidget::editTargetSelected, this, [this](int target) {
    const bool known = target >= 0 && target < static_cast<int>(m_render.items.size());
    m_document->setSelection(known ? m_render.items[static_cast<std::size_t>(target)] : SceneItem{});
  });
  connect(m_viewport, &ViewportWidget::editTargetDragFinished, this,
          [this](int target, const core::Pose&, const core::Pose& after) { onDragFinished(target, after); });
  connect(m_viewport, &ViewportWidget::editTargetDragged, this, [this](int, const core::Pose& pose) {
    m_status->setText(tr("x %1  y %2  z %3 m")
                          .arg(pose.position.x(), 0, 'f', 3)
                          .arg(pose.position.y(), 0, 'f', 3)
                          .arg(pose.position.z(), 0, 'f', 3));
  });

  // Warnings: a click selects the first item the warning names.
  connect(m_warnings, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row < 0 || row >= static_cast<int>(m_warningData.size())) return;
    const auto& names = m_warningData[static_cast<std::size_t>(row)].names;
    if (!names.empty()) m_document->setSelection(findSceneItem(m_document->scene(), names.front()));
  });

  // Simulate: poses to the view while running, then keep or reset.
  connect(m_simulate, &SceneSimulateController::posesChanged, m_viewport, &ViewportWidget::setPoses);
  connect(m_simulate, &SceneSimulateController::finished, this, [this] {
    m_simulateLabel->setText(tr("Simulated %1 s. Keep the settled poses (one undoable edit) or reset?").arg(2));
  });
  connect(m_simulate, &SceneSimulateController::ended, this, [this] {
    m_simulateBar->hide();
    showScenePoses();
    updateActions();
  });
  connect(keep, &QPushButton::clicked, m_simulate, &SceneSimulateController::keep);
  connect(reset, &QPushButton::clicked, m_simulate, &SceneSimulateController::reset);

  onSceneChanged();
}

SceneEditorWidget::~SceneEditorWidget() = default;

QString SceneEditorWidget::currentFile() const { return m_document->filePath(); }

QString SceneEditorWidget::title() const { return m_document->displayName() + (m_document->isDirty() ? "*" : ""); }

bool SceneEditorWidget::openFile(const QString& path, QString* error) {
  m_simulate->reset();
  m_resetView = true;
  QString message;
  if (!m_document->load(path, &message)) {
    showStatus(message);
    if (error) *error = message;
    return false;
  }
  showStatus(tr("Opened %1").arg(path));
  return true;
}

void SceneEditorWidget::setReadOnly(bool readOnly) {
  if (readOnly) m_simulate->reset();
  m_readOnly = readOnly;
  m_viewport->setEditMode(!readOnly);
  m_tree->setReadOnly(readOnly);
  m_inspector->setReadOnly(readOnly);
  updateActions();
}

void SceneEditorWidget::onSceneChanged() {
  // Redraw everything from the description; the camera stays unless a new file came in.
  m_render = renderScene(m_document->scene());
  if (m_resetView)
    m_viewport->setRenderDescription(m_render.description);
  else
    m_viewport->replaceRenderDescription(m_render.description);
  m_resetView = false;
  m_viewport->setPoses(m_render.poses);
  m_viewport->setEditTargets(m_render.targets);
  m_viewport->selectEditTarget(m_render.targetOf(m_document->selection()));
  for (const std::string& e : m_render.errors) showStatus(QString::fromStdString(e));
  updateWarnings();
  updateActions();
}

void SceneEditorWidget::onSelectionChanged() {
  m_viewport->selectEditTarget(m_render.targetOf(m_document->selection()));
  updateActions();
}

void SceneEditorWidget::onDragFinished(int target, const core::Pose& after) {
  if (m_readOnly || target < 0 || target >= static_cast<int>(m_render.items.size())) return;
  const SceneItem item = m_render.items[static_cast<std::size_t>(target)];
  m_document->push(new MoveItemCommand(m_document, item, after));
  showStatus(tr("Moved %1").arg(QString::fromStdString(sceneItemName(m_document->scene(), item))));
}

void SceneEditorWidget::updateWarnings() {
  // checkScene over the description; listed below, marked in the tree, tinted in the view.
  try {
    m_warningData = sim::checkScene(m_document->scene());
  } catch (const std::exception& e) {
    m_warningData.clear();
    showStatus(QString::fromStdString(e.what()));
  }
  const QSignalBlocker block(m_warnings);
  m_warnings->clear();
  std::vector<int> highlighted;
  const QIcon icon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  for (const sim::SceneWarning& w : m_warningData) {
    m_warnings->addItem(new QListWidgetItem(icon, QString::fromStdString(w.message)));
    const std::vector<int> bodies = m_render.bodiesNamed(m_document->scene(), w.names);
    highlighted.insert(highlighted.end(), bodies.begin(), bodies.end());
  }
  if (m_warningData.empty()) m_warnings->addItem(tr("No warnings."));
  m_tree->setWarnings(m_warningData);
  m_viewport->setHighlightedBodies(highlighted);
}

void SceneEditorWidget::showStatus(const QString& message) {
  m_status->setText(message);
  emit statusMessage(message);
}

void SceneEditorWidget::showScenePoses() { m_viewport->setPoses(m_render.poses); }

}  // namespace dojo::widgets
