#pragma once
// Reading a study output folder (study.json, aggregate.csv, curves/<cell>.csv) for the studio.

#include <QMap>
#include <QString>
#include <QStringList>

#include <vector>

#include "core/train/study_aggregate.h"

namespace dojo::widgets {

/// One cell of a study as study.json and aggregate.csv describe it.
struct StudyCellInfo {
  QString name;                   ///< Cell name (the curves/<name>.csv stem).
  QString scene;                  ///< Scene id of its runs.
  QString algorithm;              ///< Algorithm id of its runs.
  QMap<QString, QString> levels;  ///< Axis → level.
  QStringList runFolders;         ///< Absolute run folders, seed order.
  QStringList runStatus;          ///< study.json status per run ("finished", "running", ...).
  int finishedRuns = 0;           ///< Runs whose status is "finished".
  int plannedRuns = 0;            ///< Runs planned for the cell.
  double computeSeconds = 0.0;    ///< Sum of the runs' training wall time, seconds.
  int aggregateRow = -1;          ///< Row of StudyFolderData::aggregate.cells, −1 when not aggregated yet.
};

/// Everything the study browser shows of one study folder.
struct StudyFolderData {
  QString dir;                       ///< The study folder (absolute).
  QString name;                      ///< The study's name.
  int totalRuns = 0;                 ///< Runs planned.
  int finishedRuns = 0;              ///< Runs finished.
  QStringList axes;                  ///< Axis names (level columns).
  std::vector<StudyCellInfo> cells;  ///< Cells in grid order.
  core::StudyAggregate aggregate;    ///< aggregate.csv (empty until the study writes it).
  bool hasAggregate = false;         ///< True when aggregate.csv was read.
  QString notice;                    ///< A non-fatal note ("aggregate.csv not written yet").
};

/// Reads study.json and, when present, aggregate.csv of `dir`. False with *error naming the file
/// and the problem when study.json is missing or malformed or aggregate.csv is malformed.
bool loadStudyFolder(const QString& dir, StudyFolderData& out, QString* error = nullptr);

/// True when `dir` looks like a study folder (has study.json).
bool isStudyFolder(const QString& dir);

/// Reads curves/<cell>.csv of a study; an empty vector when the file does not exist yet. False
/// with *error naming the file and line when it is malformed. `xAxis` gets the x column's name
/// ("step" or "episode").
bool loadStudyCurve(const QString& dir, const QString& cell, std::vector<core::CurvePoint>& out,
                    QString* error = nullptr, QString* xAxis = nullptr);

/// Newest modification time (ms since epoch) of study.json, aggregate.csv and curves/, for the
/// refresh timer to see whether anything changed.
qint64 studyFolderStamp(const QString& dir);

}  // namespace dojo::widgets
