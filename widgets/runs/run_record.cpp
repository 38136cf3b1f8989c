#include "widgets/runs/run_record.h"

#include <algorithm>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSysInfo>

#include <signal.h>
#include <cerrno>

#include <yaml-cpp/yaml.h>

#include "core/train/run_log_schema.h"

namespace dojo::widgets {
namespace {

// A run whose summary says running but whose logs have been quiet this long has lost its process.
constexpr qint64 kQuietSeconds = 60;

// The evaluation mean return of a summary field ({mean_return: x} or null).
std::optional<double> evalReturn(const QJsonValue& value) {
  if (!value.isObject()) return std::nullopt;
  const QJsonValue mean = value.toObject().value("mean_return");
  if (!mean.isDouble()) return std::nullopt;
  return mean.toDouble();
}

// Scene and algorithm ids from config.yaml, when it parses.
void readConfigIds(const QString& path, RunRecord& record) {
  try {
    const YAML::Node root = YAML::LoadFile(path.toStdString());
    if (root["scene"] && root["scene"]["id"])
      record.scene = QString::fromStdString(root["scene"]["id"].as<std::string>());
    if (root["algorithm"] && root["algorithm"]["id"])
      record.algorithm = QString::fromStdString(root["algorithm"]["id"].as<std::string>());
  } catch (const std::exception&) {
    // The details pane shows the text as it is; the ids stay unknown.
  }
}

// The checkpoints/ folder: step_<N>.ckpt newest first, then best.ckpt.
std::vector<CheckpointEntry> listCheckpoints(const QString& runDir) {
  static const QRegularExpression stepName("^step_(\\d{1,18})\\.ckpt$");
  std::vector<CheckpointEntry> steps;
  std::optional<CheckpointEntry> best;
  const QDir dir(QDir(runDir).filePath("checkpoints"));
  for (const QFileInfo& info : dir.entryInfoList({"*.ckpt"}, QDir::Files)) {
    CheckpointEntry entry{info.absoluteFilePath(), info.fileName(), -1, info.size(), info.lastModified()};
    const QRegularExpressionMatch match = stepName.match(info.fileName());
    if (match.hasMatch()) {
      entry.step = match.captured(1).toLongLong();
      steps.push_back(entry);
    } else if (info.fileName() == "best.ckpt") {
      best = entry;
    }
  }
  std::sort(steps.begin(), steps.end(), [](const auto& a, const auto& b) { return a.step > b.step; });
  if (best) steps.push_back(*best);
  return steps;
}

}  // namespace

bool RunRecord::resumable() const {
  if (status == RunStatus::Running || status == RunStatus::Unreadable) return false;
  return std::any_of(checkpoints.begin(), checkpoints.end(), [](const auto& c) { return c.step >= 0; });
}

QString RunRecord::statusText() const {
  switch (status) {
    case RunStatus::Running:
      return ownedByThisProcess ? "running (this studio)" : "running";
    case RunStatus::Finished:
      return "finished";
    case RunStatus::Stopped:
      return resumable() ? "stopped, resumable" : "stopped";
    case RunStatus::Interrupted:
      return resumable() ? "interrupted, resumable" : "interrupted, no checkpoint";
    case RunStatus::Failed:
      return problem.isEmpty() ? "failed" : "failed: " + problem;
    case RunStatus::Unreadable:
      return "unreadable: " + problem;
  }
  return {};
}

bool runLockHeld(const QString& runDir, bool* self) {
  if (self) *self = false;
  QFile file(QDir(runDir).filePath("run.lock"));
  if (!file.open(QIODevice::ReadOnly)) return false;
  const QStringList lines = QString::fromUtf8(file.read(4096)).split('\n');
  bool ok = false;
  const qint64 pid = lines.value(0).trimmed().toLongLong(&ok);
  if (!ok || pid <= 0) return false;
  // A lock from another machine cannot be checked; its owner is taken to be alive.
  const QString host = lines.value(1).trimmed();
  if (!host.isEmpty() && host != QSysInfo::machineHostName()) return true;
  if (self) *self = pid == QCoreApplication::applicationPid();
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

RunRecord readRunRecord(const QString& runDir) {
  RunRecord record;
  const QFileInfo folderInfo(runDir);
  const QDir dir(runDir);
  record.path = folderInfo.absoluteFilePath();
  record.id = runDisplayName(runDir);
  record.checkpoints = listCheckpoints(runDir);
  for (const QFileInfo& info : QDir(dir.filePath("replays")).entryInfoList({"*.dreplay"}, QDir::Files, QDir::Name))
    record.recordings << info.absoluteFilePath();

  // The fingerprint: sizes and times of the files a refresh would show.
  const QFileInfo summaryInfo(dir.filePath("summary.json"));
  const QFileInfo configInfo(dir.filePath("config.yaml"));
  qint64 newest = 0;
  QStringList watched{"summary.json", "run.lock"};
  for (int log = 0; log < core::kRunLogCount; ++log)
    watched << QString::fromLatin1(core::runLogFileName(static_cast<core::RunLog>(log)));
  for (const QString& name : watched) {
    const QFileInfo info(dir.filePath(name));
    if (!info.exists()) continue;
    newest = std::max(newest, info.lastModified().toMSecsSinceEpoch());
    record.fingerprint = record.fingerprint * 31 + info.size() + info.lastModified().toMSecsSinceEpoch();
  }
  record.fingerprint =
      record.fingerprint * 31 + static_cast<qint64>(record.checkpoints.size()) * 7 + record.recordings.size();
  record.created = configInfo.exists() ? configInfo.lastModified() : folderInfo.lastModified();
  if (configInfo.exists()) readConfigIds(configInfo.absoluteFilePath(), record);

  // The parent of a fork.
  QFile parentFile(dir.filePath("parent.json"));
  if (parentFile.open(QIODevice::ReadOnly)) {
    const QJsonObject parent = QJsonDocument::fromJson(parentFile.readAll()).object();
    record.parentRun = parent.value("run").toString();
    record.parentCheckpoint = parent.value("checkpoint").toString();
  }

  bool self = false;
  const bool locked = runLockHeld(runDir, &self);
  record.ownedByThisProcess = locked && self;
  const bool hasCheckpoint =
      std::any_of(record.checkpoints.begin(), record.checkpoints.end(), [](const auto& c) { return c.step >= 0; });

  // No summary: a run that died before writing one, or not a run at all.
  QFile summaryFile(summaryInfo.absoluteFilePath());
  if (!summaryInfo.exists()) {
    if (locked) {
      record.status = RunStatus::Running;
    } else if (configInfo.exists() || hasCheckpoint) {
      record.status = RunStatus::Interrupted;
    } else {
      record.status = RunStatus::Unreadable;
      record.problem = "not a run folder (no summary.json, config.yaml or checkpoints)";
    }
    return record;
  }
  if (!summaryFile.open(QIODevice::ReadOnly)) {
    record.status = RunStatus::Unreadable;
    record.problem = "summary.json: " + summaryFile.errorString();
    return record;
  }
  QJsonParseError parseError;
  const QJsonDocument document = QJsonDocument::fromJson(summaryFile.readAll(), &parseError);
  if (parseError.error != QJsonParseError::NoError || !document.isObject()) {
    record.status = RunStatus::Unreadable;
    record.problem = parseError.error != QJsonParseError::NoError
                         ? QString("summary.json: %1 at byte %2").arg(parseError.errorString()).arg(parseError.offset)
                         : QString("summary.json: not a JSON object");
    return record;
  }

  // The headline numbers.
  const QJsonObject summary = document.object();
  if (summary.value("scene").isString()) record.scene = summary.value("scene").toString();
  if (summary.value("algorithm").isString()) record.algorithm = summary.value("algorithm").toString();
  if (summary.value("steps").isDouble()) record.steps = static_cast<long long>(summary.value("steps").toDouble());
  if (summary.value("total_steps").isDouble())
    record.totalSteps = static_cast<long long>(summary.value("total_steps").toDouble());
  record.bestEval = evalReturn(summary.value("best_eval"));
  record.lastEval = evalReturn(summary.value("last_eval"));

  // The status: "running" needs a live owner or fresh logs, else the process is gone.
  const QString status = summary.value("status").toString();
  if (status == "finished") {
    record.status = RunStatus::Finished;
  } else if (status == "interrupted") {
    record.status = RunStatus::Stopped;
  } else if (status == "failed") {
    record.status = RunStatus::Failed;
    record.problem = summary.value("error").toString();
  } else if (status == "running") {
    const qint64 quiet = (QDateTime::currentMSecsSinceEpoch() - newest) / 1000;
    const bool lockFileLeft = QFileInfo::exists(dir.filePath("run.lock"));
    record.status = locked || (!lockFileLeft && quiet < kQuietSeconds) ? RunStatus::Running : RunStatus::Interrupted;
  } else {
    record.status = RunStatus::Unreadable;
    record.problem = QString("summary.json: unknown status '%1'").arg(status);
  }
  return record;
}

namespace {

// Whether a folder holds the files of a run (even broken ones).
bool holdsRunFiles(const QDir& dir) {
  for (const char* name : {"config.yaml", "summary.json", "metrics.csv", "events.jsonl", "checkpoints"})
    if (QFileInfo::exists(dir.filePath(QString::fromLatin1(name)))) return true;
  return false;
}

// The runs below `folder`, descending at most `depth` more levels into folders without run files.
void collectRunFolders(const QString& folder, int depth, QStringList& out) {
  for (const QFileInfo& info : QDir(folder).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
    const QString path = info.absoluteFilePath();
    if (holdsRunFiles(QDir(path)) || depth <= 0) {
      out << path;
      continue;
    }
    const qsizetype before = out.size();
    collectRunFolders(path, depth - 1, out);
    if (out.size() == before) out << path;
  }
}

}  // namespace

QStringList findRunFolders(const QString& folder) {
  QStringList out;
  collectRunFolders(folder, 2, out);
  return out;
}

QString runDisplayName(const QString& runDir) {
  static const QRegularExpression seedFolder("^seed\\d+$");
  // "RUN/" (as shell completion types it) names the same run as "RUN".
  const QFileInfo info(QDir::cleanPath(runDir));
  if (!seedFolder.match(info.fileName()).hasMatch()) return info.fileName();
  return QFileInfo(info.absolutePath()).fileName() + "/" + info.fileName();
}

}  // namespace dojo::widgets
