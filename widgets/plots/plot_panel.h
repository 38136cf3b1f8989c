#pragma once

#include <QList>
#include <QPointer>
#include <QSize>
#include <QStringList>
#include <QWidget>

#include <map>

#include "widgets/plots/plot_export.h"
#include "widgets/plots/plot_settings.h"

class QScrollArea;
class QSplitter;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;
class QVBoxLayout;

namespace dojo::widgets {

class MetricSeriesModel;
class PlotControlsWidget;
class PlotWidget;

/// What PlotPanel::exportAll wrote.
struct PlotExportReport {
  bool ok = true;      ///< True when every file was written.
  QStringList files;   ///< Absolute paths of the files written.
  QStringList errors;  ///< One message per file that failed.
};

/// All metric plots of a MetricSeriesModel: one PlotWidget per key, grouped into sections
/// (rollout, reward, train, eval, others), laid out in a grid, sharing one settings row
/// (smoothing, x-axis mode, log y). A checkable key tree on the left picks the keys shown.
class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  /// Creates the panel over `model` (which must outlive the panel); keys appear as they are logged.
  explicit PlotPanel(MetricSeriesModel* model, QWidget* parent = nullptr);
  ~PlotPanel() override;

  /// The settings shared by every plot.
  PlotSettings settings() const { return m_settings; }
  /// Applies settings to every plot and to the controls row.
  void setSettings(const PlotSettings& settings);

  /// Keys whose plots are shown, in display order.
  QStringList shownKeys() const;
  /// True if the plot of `key` is shown.
  bool isKeyShown(const QString& key) const;
  /// Shows or hides the plot of one key (unknown keys are ignored).
  void setKeyShown(const QString& key, bool shown);
  /// Shows exactly the given keys.
  void setShownKeys(const QStringList& keys);
  /// Whether keys appearing later are shown right away (default true).
  void setNewKeysShown(bool shown) { m_newKeysShown = shown; }

  /// Plots per grid row, ≥ 1 (default 2).
  void setColumns(int columns);
  /// Plots per grid row.
  int columns() const { return m_columns; }

  /// The plot of a key, or nullptr if the model has no such key.
  PlotWidget* plotForKey(const QString& key) const;
  /// The shown plots, in display order.
  QList<PlotWidget*> shownPlots() const;
  /// The plot last clicked or selected (or the first shown one); nullptr when nothing is shown.
  PlotWidget* currentPlot() const;
  /// Makes the plot of `key` the current one (what exports act on); false for an unknown key.
  bool selectPlot(const QString& key);

  /// Shows or hides the key list beside the plots (what the Keys button toggles).
  void setKeyListVisible(bool visible);
  /// True when the key list is shown.
  bool isKeyListVisible() const;

  /// The model the plots show (nullptr once it was destroyed).
  MetricSeriesModel* model() const;

  /// The shared settings row, exposed for tests.
  PlotControlsWidget* controls() const { return m_controls; }
  /// The key selector, exposed for tests.
  QTreeWidget* keyTree() const { return m_tree; }

  /// Writes the current plot as an image of the given size; false (with *error) on failure.
  bool exportCurrent(const QString& path, ImageFormat format, QSize size = QSize(900, 560), QString* error = nullptr);
  /// Writes the current plot's data as CSV (see writePlotCsv); false (with *error) on failure.
  bool exportCurrentCsv(const QString& path, QString* error = nullptr);
  /// Writes every shown plot as <stem>.png/.pdf/.svg/.csv, plus metrics_long.csv and events.csv,
  /// into `folder` (created if missing); <stem> is the key with '/' etc. replaced by '_'.
  PlotExportReport exportAll(const QString& folder, QSize size = QSize(900, 560));

 signals:
  /// The shared settings changed (by the controls row or setSettings).
  void settingsChanged(const dojo::widgets::PlotSettings& settings);

 private:
  void syncKeys();
  void addKey(const QString& key);
  void relayout();
  void rebuildTree();
  void onTreeItemChanged(QTreeWidgetItem* item, int column);
  void exportCurrentInteractively(ImageFormat format);
  void exportCurrentCsvInteractively();
  void exportAllInteractively();

  QPointer<MetricSeriesModel> m_model;
  PlotSettings m_settings;
  PlotControlsWidget* m_controls = nullptr;
  QToolButton* m_keysButton = nullptr;
  QToolButton* m_exportButton = nullptr;
  QSplitter* m_splitter = nullptr;
  QTreeWidget* m_tree = nullptr;
  QScrollArea* m_scroll = nullptr;
  QWidget* m_content = nullptr;
  QVBoxLayout* m_contentLayout = nullptr;
  QList<QWidget*> m_sections;
  std::map<QString, PlotWidget*> m_plots;
  std::map<QString, bool> m_shown;
  QString m_currentKey;
  int m_columns = 2;
  bool m_newKeysShown = true;
  bool m_updatingTree = false;
};

}  // namespace dojo::widgets
