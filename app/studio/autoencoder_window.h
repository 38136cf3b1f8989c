#pragma once
// AutoencoderWindow: the studio's window over an autoencoder run (loss curves, reconstructions).

#include <QMainWindow>

namespace dojo::widgets {
class AutoencoderPanel;
}

namespace dojo::app {

/// A widgets::AutoencoderPanel with File ▸ Open run… and Open dataset…; problems go to the
/// status bar, never to a modal box (so tests and scripts can drive it).
class AutoencoderWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit AutoencoderWindow(QWidget* parent = nullptr);

  /// Opens an autoencoder run folder; false (reason in the status bar) when it cannot be read.
  bool openRun(const QString& dir);
  /// Shows a dataset's first images beside their reconstructions.
  bool openDataset(const QString& path);
  widgets::AutoencoderPanel* panel() const { return m_panel; }

 private:
  widgets::AutoencoderPanel* m_panel = nullptr;
};

/// Opens an AutoencoderWindow over `dir` (asks for a folder when empty); deletes itself when closed.
/// Returns it, or nullptr when the user cancelled.
AutoencoderWindow* showAutoencoderWindow(QWidget* parent, const QString& dir = {});

}  // namespace dojo::app
