// The autoencoder window: the panel as central widget, a File menu, messages in the status bar.
#include "app/studio/autoencoder_window.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QStatusBar>

#include "widgets/autoencoder/autoencoder_panel.h"

namespace dojo::app {

AutoencoderWindow::AutoencoderWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Autoencoder"));
  m_panel = new widgets::AutoencoderPanel(this);
  setCentralWidget(m_panel);
  connect(m_panel, &widgets::AutoencoderPanel::status, this,
          [this](const QString& text) { statusBar()->showMessage(text); });
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open run…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Autoencoder run folder"));
    if (!dir.isEmpty()) openRun(dir);
  });
  file->addAction(tr("Open dataset…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Image dataset"), {}, tr("Image datasets (*.dataset)"));
    if (!path.isEmpty()) openDataset(path);
  });
  resize(900, 760);
}

bool AutoencoderWindow::openRun(const QString& dir) {
  QString error;
  const bool ok = m_panel->openRun(dir, &error);
  if (ok) setWindowTitle(tr("Autoencoder — %1").arg(QFileInfo(dir).fileName()));
  if (!ok) statusBar()->showMessage(error);
  return ok;
}

bool AutoencoderWindow::openDataset(const QString& path) {
  QString error;
  const bool ok = m_panel->openDataset(path, 8, &error);
  if (!ok) statusBar()->showMessage(error);
  return ok;
}

AutoencoderWindow* showAutoencoderWindow(QWidget* parent, const QString& dir) {
  QString folder = dir;
  if (folder.isEmpty()) folder = QFileDialog::getExistingDirectory(parent, QObject::tr("Autoencoder run folder"));
  if (folder.isEmpty()) return nullptr;
  auto* window = new AutoencoderWindow(parent);
  window->setWindowFlag(Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->openRun(folder);
  window->show();
  return window;
}

}  // namespace dojo::app
