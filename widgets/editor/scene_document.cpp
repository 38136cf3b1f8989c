#include "widgets/editor/scene_document.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

#include "core/sim/scene_file_writer.h"
#include "widgets/editor/scene_commands.h"

namespace dojo::widgets {

namespace {

constexpr const char* kAutosaveSuffix = ".autosave.yaml";
constexpr const char* kOriginSuffix = ".autosave.origin";

// A new scene: default physics and nothing in it.
sim::SceneDescription emptyScene() {
  sim::SceneDescription scene;
  scene.file = "untitled.yaml";
  return scene;
}

// The text written next to an autosave copy: the edited file's path.
QString originPathFor(const QString& autosaveFile) {
  QString origin = autosaveFile;
  origin.chop(static_cast<int>(qstrlen(kAutosaveSuffix)));
  return origin + kOriginSuffix;
}

}  // namespace

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {
  qRegisterMetaType<SceneItem>();
  m_scene = emptyScene();
  m_autosaveDir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
  m_autosaveTimer.setSingleShot(true);
  m_autosaveTimer.setInterval(3000);
  connect(&m_autosaveTimer, &QTimer::timeout, this, [this] { writeAutosave(); });
  // The dirty marker follows the stack; every edit (re)starts the autosave countdown.
  connect(&m_stack, &QUndoStack::cleanChanged, this, [this] { emitTitle(); });
  // Back at the saved state (undo), this document's own copy is stale; copies of other sessions stay.
  connect(&m_stack, &QUndoStack::indexChanged, this, [this] {
    if (isDirty()) {
      m_autosaveTimer.start();
    } else if (!m_writtenAutosave.isEmpty()) {
      QFile::remove(m_writtenAutosave);
      QFile::remove(originPathFor(m_writtenAutosave));
      m_writtenAutosave.clear();
    }
  });
}

SceneDocument::~SceneDocument() {
  // The stack clears itself (with signals) when destroyed; nothing of this object may react then.
  QObject::disconnect(&m_stack, nullptr, this, nullptr);
}

QString SceneDocument::displayName() const {
  return m_path.isEmpty() ? QStringLiteral("untitled.yaml") : QFileInfo(m_path).fileName();
}

void SceneDocument::newScene() { resetTo(emptyScene(), {}); }

bool SceneDocument::load(const QString& path, QString* error) {
  try {
    resetTo(sim::loadSceneFile(path.toStdString()), path);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool SceneDocument::save(QString* error) {
  if (m_path.isEmpty()) {
    if (error) *error = tr("The scene has no file yet; use Save as.");
    return false;
  }
  return saveAs(m_path, error);
}

bool SceneDocument::saveAs(const QString& path, QString* error) {
  try {
    sim::saveSceneFile(m_scene, path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  // The old file's autosave goes; the stack's current state is now the saved one.
  discardAutosave();
  m_path = path;
  m_scene.file = path.toStdString();
  m_stack.setClean();
  emitTitle();
  return true;
}

bool SceneDocument::revert(QString* error) {
  if (m_path.isEmpty()) {
    newScene();
    return true;
  }
  discardAutosave();
  return load(m_path, error);
}

void SceneDocument::setSelection(const SceneItem& item) {
  const SceneItem next = sceneItemExists(m_scene, item) ? item : SceneItem{};
  if (next == m_selection) return;
  m_selection = next;
  emit selectionChanged(m_selection);
}

void SceneDocument::push(QUndoCommand* command) { m_stack.push(command); }

void SceneDocument::setScene(const sim::SceneDescription& scene, const SceneItem& selection) {
  m_scene = scene;
  emit changed();
  // Re-emit the selection even when the index is unchanged: the item's properties may differ.
  m_selection = sceneItemExists(m_scene, selection) ? selection : SceneItem{};
  emit selectionChanged(m_selection);
}

void SceneDocument::resetTo(const sim::SceneDescription& scene, const QString& path) {
  m_stack.clear();
  m_path = path;
  setScene(scene, {});
  emitTitle();
}

void SceneDocument::emitTitle() { emit titleChanged(displayName() + (isDirty() ? "*" : "")); }

void SceneDocument::setAutosaveDir(const QString& dir) { m_autosaveDir = dir; }

QString SceneDocument::autosavePath() const {
  return QDir(m_autosaveDir).filePath(QFileInfo(displayName()).completeBaseName() + kAutosaveSuffix);
}

bool SceneDocument::writeAutosave() {
  m_autosaveTimer.stop();
  if (!isDirty()) return true;
  // The copy, then a sidecar naming the file it belongs to; each written whole or not at all.
  const QString path = autosavePath();
  if (!QDir().mkpath(m_autosaveDir)) return false;
  QSaveFile copy(path);
  QSaveFile origin(originPathFor(path));
  if (!copy.open(QIODevice::WriteOnly) || !origin.open(QIODevice::WriteOnly)) return false;
  copy.write(QByteArray::fromStdString(sim::sceneToYaml(m_scene)));
  origin.write(m_path.toUtf8());
  if (!copy.commit() || !origin.commit()) return false;
  m_writtenAutosave = path;
  return true;
}

void SceneDocument::discardAutosave() {
  m_autosaveTimer.stop();
  for (const QString& path : {m_writtenAutosave, autosavePath()}) {
    if (path.isEmpty()) continue;
    QFile::remove(path);
    QFile::remove(originPathFor(path));
  }
  m_writtenAutosave.clear();
}

void SceneDocument::removeAutosave(const SceneAutosave& autosave) {
  QFile::remove(autosave.autosaveFile);
  QFile::remove(originPathFor(autosave.autosaveFile));
}

std::optional<SceneAutosave> SceneDocument::findAutosave(const QString& dir) {
  const QFileInfoList files = QDir(dir).entryInfoList({QString("*") + kAutosaveSuffix}, QDir::Files, QDir::Time);
  if (files.isEmpty()) return std::nullopt;
  SceneAutosave found;
  found.autosaveFile = files.front().absoluteFilePath();
  found.written = files.front().lastModified();
  QFile origin(originPathFor(found.autosaveFile));
  if (origin.open(QIODevice::ReadOnly)) found.originalFile = QString::fromUtf8(origin.readAll()).trimmed();
  return found;
}

bool SceneDocument::recoverAutosave(const SceneAutosave& autosave, QString* error) {
  // Parse the copy first so that a damaged one leaves the document as it is.
  QFile file(autosave.autosaveFile);
  if (!file.open(QIODevice::ReadOnly)) {
    if (error) *error = tr("Cannot read %1").arg(autosave.autosaveFile);
    return false;
  }
  sim::SceneDescription recovered;
  try {
    recovered = sim::parseSceneText(file.readAll().toStdString(), autosave.autosaveFile.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  // Open the original (or start untitled), then apply the recovered scene as one unsaved edit.
  if (autosave.originalFile.isEmpty() || !QFileInfo::exists(autosave.originalFile) || !load(autosave.originalFile))
    newScene();
  recovered.file = m_path.isEmpty() ? "untitled.yaml" : m_path.toStdString();
  push(new ReplaceSceneCommand(this, tr("Recover autosave"), recovered));
  return true;
}

}  // namespace dojo::widgets
