#pragma once
// SweepWindow: the studio's window over one sweep folder (robodojo sweep --out DIR): the trials
// table, the optimization history, parameter-vs-objective scatter plots and Optuna's parameter
// importances, refreshed in the background while workers run; a trial opens as a run.

#include <QMainWindow>
#include <QProcess>
#include <functional>

#include "app/studio/sweep_state.h"

class QComboBox;
class QCustomPlot;
class QLabel;
class QTableWidget;
class QTabWidget;
class QTimer;

namespace dojo::app {

class SweepWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit SweepWindow(QWidget* parent = nullptr);
  /// Ends a refresh still running (without showing its result).
  ~SweepWindow() override;

  /// Opens a sweep folder (it holds sweep.json); shows its last state at once and starts the
  /// refresh timer. False when the folder is no sweep folder.
  bool openSweep(const QString& dir);
  /// Shows a state (what a refresh does after reading sweep_state.json).
  void showState(const SweepState& state);
  /// Asks the worker program for a fresh sweep_state.json now (in the background).
  void refresh();
  /// Refresh period in milliseconds (0 stops the timer).
  void setRefreshInterval(int milliseconds);
  /// Where "Open as run" sends a trial's run folder (the main window's run plots).
  void setOpenRunHandler(std::function<void(const QString&)> handler) { m_openRun = std::move(handler); }
  /// Writes the importance chart (PDF for a .pdf suffix, else PNG); false on failure.
  bool exportImportances(const QString& path, int width = 900, int height = 520);

  const SweepState& state() const { return m_state; }
  QTableWidget* trialsTable() const { return m_table; }
  QTabWidget* tabs() const { return m_tabs; }
  QCustomPlot* historyPlot() const { return m_history; }
  QCustomPlot* scatterPlot() const { return m_scatter; }
  QCustomPlot* importancePlot() const { return m_importance; }
  QComboBox* scatterParam() const { return m_scatterParam; }
  /// The selected trial's number, or -1.
  int selectedTrial() const;

 signals:
  /// A new state was shown.
  void stateShown();

 private:
  void fillTable();
  void drawHistory();
  void drawScatter();
  void drawImportances();
  void openSelectedTrial();

  QString m_dir;
  SweepState m_state;
  QLabel* m_summary = nullptr;
  QTableWidget* m_table = nullptr;
  QTabWidget* m_tabs = nullptr;
  QCustomPlot* m_history = nullptr;
  QCustomPlot* m_scatter = nullptr;
  QCustomPlot* m_importance = nullptr;
  QComboBox* m_scatterParam = nullptr;
  QTimer* m_timer = nullptr;
  QProcess* m_status = nullptr;
  std::function<void(const QString&)> m_openRun;
};

/// Opens a SweepWindow over `dir` (asks for a folder when empty); deletes itself when closed.
SweepWindow* showSweepWindow(QWidget* parent, const QString& dir = {},
                             std::function<void(const QString&)> openRun = {});

/// Asks for a sweep file and starts `robodojo sweep FILE --workers N` detached on this machine,
/// in <workspace>/sweeps/<file stem>, then opens its window. Returns the window, or nullptr when cancelled or the start
/// failed.
SweepWindow* startSweepFromStudio(QWidget* parent, const QString& workspace,
                                  std::function<void(const QString&)> openRun = {});

}  // namespace dojo::app
