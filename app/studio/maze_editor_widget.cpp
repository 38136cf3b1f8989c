#include "app/studio/maze_editor_widget.h"

#include <QAction>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLinearGradient>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmap>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>

#include "widgets/viewport/viewport_widget.h"

namespace dojo::app {

/// One undoable edit: the grid before and after.
class MazeTextCommand : public QUndoCommand {
 public:
  MazeTextCommand(MazeEditorWidget* editor, MazeEditGrid before, MazeEditGrid after, const QString& label)
      : QUndoCommand(label), m_editor(editor), m_before(std::move(before)), m_after(std::move(after)) {}
  void undo() override { m_editor->applyGrid(m_before); }
  void redo() override { m_editor->applyGrid(m_after); }

 private:
  MazeEditorWidget* m_editor;
  MazeEditGrid m_before, m_after;
};

MazeEditorWidget::MazeEditorWidget(QWidget* parent)
    : QWidget(parent),
      m_undo(new QUndoStack(this)),
      m_viewport(new widgets::ViewportWidget(this)),
      m_status(new QLabel(this)),
      m_legend(new QLabel(this)) {
  // Toolbar, viewport, then the validation line and the colour bar.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  buildToolbar();
  layout->addWidget(findChild<QToolBar*>());
  layout->addWidget(m_viewport, 1);
  auto* bottom = new QHBoxLayout;
  m_status->setWordWrap(true);
  m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  bottom->addWidget(m_status, 1);
  bottom->addWidget(m_legend);
  layout->addLayout(bottom);
  m_legend->hide();
  m_viewport->installEventFilter(this);
  connect(m_undo, &QUndoStack::cleanChanged, this, [this] { updateStatus(); });
  newMaze(10, 10);
}

MazeEditorWidget::~MazeEditorWidget() {
  // Commands refer back to this widget; drop them before it goes.
  m_undo->clear();
}

void MazeEditorWidget::buildToolbar() {
  auto* bar = new QToolBar(this);
  bar->addAction(tr("New…"), this, [this] {
    bool ok = false;
    const int size = QInputDialog::getInt(this, tr("New maze"), tr("Rows = columns (4–200)"), 10, 4, 200, 1, &ok);
    if (ok) newMaze(size, size);
  });
  bar->addAction(tr("Open…"), this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open maze"), m_filePath, tr("Mazes (*.txt);;All files (*)"));
    if (!path.isEmpty()) openFile(path);
  });
  bar->addAction(tr("Save"), this, [this] { save(); });
  bar->addAction(tr("Save as…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save maze as"), m_filePath, tr("Mazes (*.txt)"));
    if (!path.isEmpty()) saveAs(path);
  });
  bar->addSeparator();
  QAction* undo = m_undo->createUndoAction(this, tr("Undo"));
  QAction* redo = m_undo->createRedoAction(this, tr("Redo"));
  undo->setShortcut(QKeySequence::Undo);
  redo->setShortcut(QKeySequence::Redo);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  bar->addAction(tr("Heatmap…"), this, [this] {
    const QString path = QFileDialog::getExistingDirectory(this, tr("Maze run folder for the heatmap"));
    if (!path.isEmpty()) loadHeatmap(path);
  });
  bar->addAction(tr("Clear heatmap"), this, [this] { clearHeatmap(); });
  bar->addAction(tr("Export CSV…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export heatmap CSV"), "heatmap.csv", tr("CSV (*.csv)"));
    QString error;
    if (!path.isEmpty() && !exportHeatmapCsv(path, &error)) message(tr("Export heatmap"), error);
  });
  bar->addAction(tr("Export PNG…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export maze image"), "maze.png", tr("PNG (*.png)"));
    QString error;
    if (!path.isEmpty() && !exportPng(path, &error)) message(tr("Export image"), error);
  });
}

bool MazeEditorWidget::isModified() const { return !m_undo->isClean(); }

QString MazeEditorWidget::source() const { return m_filePath.isEmpty() ? tr("untitled maze") : m_filePath; }

void MazeEditorWidget::message(const QString& title, const QString& text) {
  m_status->setText(text);
  m_status->setStyleSheet("color: #b00020;");
  if (!m_quiet) QMessageBox::warning(this, title, text);
}

void MazeEditorWidget::setText(const QString& text, const QString& filePath) {
  m_filePath = filePath;
  m_undo->clear();
  m_heat.reset();
  applyGrid(MazeEditGrid::fromText(text.toStdString()));
  rebuildScene(false);
}

void MazeEditorWidget::newMaze(int height, int width) {
  setText(QString::fromStdString(MazeEditGrid::blank(height, width).text()));
}

void MazeEditorWidget::applyGrid(const MazeEditGrid& grid) {
  // A layout change makes a shown heatmap stale unless the size still fits (undo back to it).
  m_grid = grid;
  m_validation = QString::fromStdString(validateMazeText(m_grid.text(), source().toStdString()));
  rebuildScene(true);
  updateStatus();
  emit textChanged();
}

void MazeEditorWidget::pushEdit(const MazeEditGrid& next, const QString& label) {
  m_undo->push(new MazeTextCommand(this, m_grid, next, label));
}

void MazeEditorWidget::cellClicked(int row, int col) {
  if (const auto next = m_grid.toggledWall(row, col))
    pushEdit(*next, m_grid.at(row, col) == '#' ? tr("Free cell %1,%2").arg(row).arg(col)
                                               : tr("Wall at %1,%2").arg(row).arg(col));
}

void MazeEditorWidget::moveMarker(int row, int col, int toRow, int toCol) {
  if (const auto next = m_grid.movedMarker(row, col, toRow, toCol))
    pushEdit(*next, tr("Move %1 to %2,%3").arg(QChar::fromLatin1(m_grid.at(row, col))).arg(toRow).arg(toCol));
}

void MazeEditorWidget::rebuildScene(bool keepCamera) {
  // Rebuilt after every edit; the camera stays where the user put it.
  const bool heatFits = m_heat && m_heat->height == m_grid.height() && m_heat->width == m_grid.width();
  m_scene = buildMazeEditScene(m_grid, heatFits ? &*m_heat : nullptr);
  const widgets::OrbitCamera camera = m_viewport->camera();
  m_viewport->setRenderDescription(m_scene.description);
  if (keepCamera && m_sceneShown) m_viewport->camera() = camera;
  m_viewport->setPoses(m_scene.poses);
  m_viewport->update();
  m_sceneShown = true;

  // The colour bar: a gradient between the smallest and largest value.
  m_legend->setVisible(heatFits);
  if (heatFits) {
    QPixmap bar(140, 14);
    QPainter painter(&bar);
    for (int x = 0; x < bar.width(); ++x) {
      const Eigen::Vector4f c = heatColour(static_cast<double>(x) / (bar.width() - 1));
      painter.setPen(QColor::fromRgbF(c[0], c[1], c[2]));
      painter.drawLine(x, 0, x, bar.height());
    }
    painter.end();
    m_legend->setPixmap(bar);
    m_legend->setToolTip(
        tr("value %1 (left) to %2 (right)").arg(m_scene.heatMin, 0, 'g', 4).arg(m_scene.heatMax, 0, 'g', 4));
  }
}

void MazeEditorWidget::updateStatus() {
  // The parser's verdict, plus the heatmap's range and source.
  QString text;
  if (m_validation.isEmpty()) {
    const scenes::MazeLayout maze = scenes::parseMaze(m_grid.text(), source().toStdString());
    text = tr("Valid maze, %1 × %2, %3 start(s), %4 goal(s)%5")
               .arg(maze.height)
               .arg(maze.width)
               .arg(maze.starts.size())
               .arg(maze.goals.size())
               .arg(isModified() ? tr(" — modified") : QString());
    m_status->setStyleSheet("color: #1b5e20;");
  } else {
    text = tr("Invalid (cannot save): %1").arg(m_validation);
    m_status->setStyleSheet("color: #b00020;");
  }
  if (!m_legend->isHidden())
    text += tr("   |   value of %1: %2 … %3")
                .arg(m_heatSource)
                .arg(m_scene.heatMin, 0, 'g', 4)
                .arg(m_scene.heatMax, 0, 'g', 4);
  m_status->setText(text);
}

std::optional<MazeBodyRole> MazeEditorWidget::roleAt(const QPoint& position) const {
  const int body = m_viewport->bodyAt(position);
  if (body < 0 || body >= static_cast<int>(m_scene.roles.size())) return std::nullopt;
  return m_scene.roles[static_cast<std::size_t>(body)];
}

bool MazeEditorWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched != m_viewport ||
      (event->type() != QEvent::MouseButtonPress && event->type() != QEvent::MouseButtonRelease))
    return QWidget::eventFilter(watched, event);
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (mouse->button() != Qt::LeftButton || (mouse->modifiers() & Qt::ShiftModifier)) return false;
  const QPoint position = mouse->position().toPoint();
  using Kind = MazeBodyRole::Kind;
  if (event->type() == QEvent::MouseButtonPress) {
    // A press on a marker starts a move (the camera stays); on a cell it may become a click.
    m_pressPosition = position;
    const auto role = roleAt(position);
    m_dragFrom.reset();
    m_clickOn.reset();
    if (role && (role->kind == Kind::Start || role->kind == Kind::Goal)) {
      m_dragFrom = role;
      return true;
    }
    m_clickOn = role;
    return false;
  }
  // Release: finish a marker move, or toggle the clicked cell when the mouse stayed put.
  if (m_dragFrom) {
    const MazeBodyRole from = *m_dragFrom;
    m_dragFrom.reset();
    if (const auto to = roleAt(position); to && to->kind == Kind::Floor)
      moveMarker(from.row, from.col, to->row, to->col);
    return true;
  }
  if (m_clickOn && (position - m_pressPosition).manhattanLength() <= 4) {
    const auto role = roleAt(position);
    if (role && role->row == m_clickOn->row && role->col == m_clickOn->col) cellClicked(role->row, role->col);
  }
  m_clickOn.reset();
  return false;
}

MazeEditorWidget* showMazeEditor(QWidget* parent, const QString& mazeFile) {
  auto* editor = new MazeEditorWidget(parent);
  editor->setWindowFlag(Qt::Window);
  editor->setAttribute(Qt::WA_DeleteOnClose);
  editor->setWindowTitle(QObject::tr("Maze editor"));
  if (!mazeFile.isEmpty()) editor->openFile(mazeFile);
  editor->resize(1000, 760);
  editor->show();
  return editor;
}

}  // namespace dojo::app
