#include "widgets/study/study_folder.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <exception>

#include "core/base/input_error.h"
#include "widgets/common/fail_with.h"

namespace dojo::widgets {

bool isStudyFolder(const QString& dir) { return QFileInfo(QDir(dir).filePath("study.json")).isFile(); }

bool loadStudyFolder(const QString& dir, StudyFolderData& out, QString* error) {
  out = StudyFolderData{};
  out.dir = QFileInfo(dir).absoluteFilePath();
  const QDir folder(out.dir);

  // study.json: the plan (cells, runs) and their progress.
  const QString jsonPath = folder.filePath("study.json");
  QFile jsonFile(jsonPath);
  if (!jsonFile.open(QIODevice::ReadOnly)) return failWith(error, jsonPath + ": cannot read (not a study folder?)");
  QJsonParseError parseError;
  const QJsonDocument document = QJsonDocument::fromJson(jsonFile.readAll(), &parseError);
  if (parseError.error != QJsonParseError::NoError || !document.isObject())
    return failWith(error, jsonPath + ": malformed JSON at offset " + QString::number(parseError.offset) + " (" +
                               parseError.errorString() + ")");
  const QJsonObject root = document.object();
  if (!root.value("cells").isArray() || !root.value("runs").isArray())
    return failWith(error, jsonPath + ": no 'cells' or 'runs' list");
  out.name = root.value("name").toString(QFileInfo(out.dir).fileName());

  // Cells, then each run attached to its cell.
  for (const QJsonValue& value : root.value("cells").toArray()) {
    const QJsonObject cell = value.toObject();
    StudyCellInfo info;
    info.name = cell.value("name").toString();
    if (info.name.isEmpty()) return failWith(error, jsonPath + ": a cell without a name");
    info.scene = cell.value("scene").toString();
    info.algorithm = cell.value("algorithm").toString();
    const QJsonObject levels = cell.value("levels").toObject();
    for (auto it = levels.begin(); it != levels.end(); ++it) info.levels.insert(it.key(), it.value().toString());
    if (out.cells.empty()) out.axes = levels.keys();
    out.cells.push_back(info);
  }
  for (const QJsonValue& value : root.value("runs").toArray()) {
    const QJsonObject run = value.toObject();
    const QString cellName = run.value("cell").toString();
    auto cell =
        std::find_if(out.cells.begin(), out.cells.end(), [&](const StudyCellInfo& c) { return c.name == cellName; });
    if (cell == out.cells.end()) return failWith(error, jsonPath + ": run of unknown cell '" + cellName + "'");
    const QString status = run.value("status").toString();
    cell->runFolders << QFileInfo(folder.filePath(run.value("folder").toString())).absoluteFilePath();
    cell->runStatus << status;
    cell->plannedRuns += 1;
    cell->finishedRuns += status == "finished";
    cell->computeSeconds += run.value("wall_time").toDouble();
    out.totalRuns += 1;
    out.finishedRuns += status == "finished";
  }

  // aggregate.csv, once the study has written it; its axis order is the table's.
  const QString aggregatePath = folder.filePath("aggregate.csv");
  if (!QFileInfo(aggregatePath).isFile()) {
    out.notice = aggregatePath + ": not written yet (the table fills in as runs finish)";
    return true;
  }
  try {
    out.aggregate = core::readAggregateCsv(aggregatePath.toStdString());
  } catch (const core::InputError& e) {
    return failWith(error, QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    return failWith(error, aggregatePath + ": " + QString::fromStdString(e.what()));
  }
  out.hasAggregate = true;
  out.axes.clear();
  for (const std::string& axis : out.aggregate.axes) out.axes << QString::fromStdString(axis);
  for (std::size_t row = 0; row < out.aggregate.cells.size(); ++row) {
    const QString name = QString::fromStdString(out.aggregate.cells[row].cell);
    auto cell =
        std::find_if(out.cells.begin(), out.cells.end(), [&](const StudyCellInfo& c) { return c.name == name; });
    if (cell == out.cells.end()) {
      // A cell only the aggregate knows (study.json of another plan): still shown.
      StudyCellInfo info;
      info.name = name;
      for (std::size_t a = 0; a < out.aggregate.axes.size() && a < out.aggregate.cells[row].levels.size(); ++a)
        info.levels.insert(out.axes[static_cast<int>(a)], QString::fromStdString(out.aggregate.cells[row].levels[a]));
      info.plannedRuns = out.aggregate.cells[row].plannedRuns;
      info.finishedRuns = out.aggregate.cells[row].finishedRuns;
      out.cells.push_back(info);
      cell = out.cells.end() - 1;
    }
    cell->aggregateRow = static_cast<int>(row);
  }
  return true;
}

bool loadStudyCurve(const QString& dir, const QString& cell, std::vector<core::CurvePoint>& out, QString* error,
                    QString* xAxis) {
  out.clear();
  const QString path = QDir(dir).filePath("curves/" + cell + ".csv");
  if (!QFileInfo(path).isFile()) return true;
  try {
    std::string axis;
    out = core::readCurveCsv(path.toStdString(), &axis);
    if (xAxis) *xAxis = QString::fromStdString(axis);
  } catch (const std::exception& e) {
    return failWith(error, QString::fromStdString(e.what()));
  }
  return true;
}

qint64 studyFolderStamp(const QString& dir) {
  const QDir folder(dir);
  qint64 stamp = 0;
  for (const QString& name :
       {QStringLiteral("study.json"), QStringLiteral("aggregate.csv"), QStringLiteral("curves")}) {
    const QFileInfo info(folder.filePath(name));
    if (info.exists()) stamp = std::max(stamp, info.lastModified().toMSecsSinceEpoch());
  }
  return stamp;
}

}  // namespace dojo::widgets
