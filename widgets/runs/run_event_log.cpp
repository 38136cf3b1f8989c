#include "widgets/runs/run_event_log.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace dojo::widgets {
namespace {

// A JSON value as short text ("0.0005", "true", "[64, 64]").
QString valueText(const QJsonValue& value) {
  if (value.isDouble()) return QString::number(value.toDouble(), 'g', 6);
  if (value.isBool()) return value.toBool() ? "true" : "false";
  if (value.isString()) return value.toString();
  if (value.isNull()) return "null";
  if (value.isArray()) {
    QStringList parts;
    for (const QJsonValue& item : value.toArray()) parts << valueText(item);
    return "[" + parts.join(", ") + "]";
  }
  return "?";
}

}  // namespace

RunEventLog RunEventLog::read(const QString& path) {
  RunEventLog log;
  QFile file(path);
  if (!file.exists()) return log;
  if (!file.open(QIODevice::ReadOnly)) {
    log.problems << QString("%1: %2").arg(path, file.errorString());
    return log;
  }
  const QByteArray content = file.readAll();
  const QList<QByteArray> lines = content.split('\n');
  // The last element is what follows the final '\n': empty, or a torn line a crash left.
  for (qsizetype i = 0; i + 1 < lines.size(); ++i) {
    if (lines[i].trimmed().isEmpty()) continue;
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(lines[i], &error);
    if (!document.isObject()) {
      log.problems << QString("events.jsonl line %1: %2")
                          .arg(i + 1)
                          .arg(error.error != QJsonParseError::NoError ? error.errorString()
                                                                       : QString("not an object"));
      continue;
    }
    // Known fields go to members, the rest to the detail text.
    const QJsonObject object = document.object();
    RunEvent event;
    event.step = static_cast<long long>(object.value("step").toDouble());
    event.wallTime = object.value("wall_time").toDouble();
    event.type = object.value("type").toString();
    event.section = object.value("section").toString();
    event.key = object.value("key").toString();
    if (object.contains("old")) event.oldValue = valueText(object.value("old"));
    if (object.contains("new")) event.newValue = valueText(object.value("new"));
    event.reason = object.value("reason").toString();
    if (object.contains("success_rate")) event.successRate = valueText(object.value("success_rate"));
    if (object.contains("window_episodes")) event.windowEpisodes = valueText(object.value("window_episodes"));
    QStringList detail;
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!QStringList{"step", "wall_time", "type", "section", "key", "old", "new"}.contains(it.key()))
        detail << it.key() + ": " + valueText(it.value());
    event.detail = detail.join(", ");
    log.events.push_back(event);
  }
  return log;
}

std::vector<RunEvent> RunEventLog::edits() const {
  std::vector<RunEvent> out;
  for (const RunEvent& event : events)
    if (event.type == "param") out.push_back(event);
  return out;
}

EventMarker curriculumAdvanceMarker(double step, double wallTime, const QString& oldLevel, const QString& newLevel,
                                    const QString& successRate, const QString& windowEpisodes) {
  EventMarker marker;
  marker.step = std::max(0.0, step);
  marker.wallTime = std::max(0.0, wallTime);
  marker.label = QString::fromUtf8("λ ") + newLevel;
  marker.tooltip = QString::fromUtf8("curriculum level %1 → %2 (success rate %3 over %4 episodes)")
                       .arg(oldLevel, newLevel, successRate, windowEpisodes);
  return marker;
}

std::optional<EventMarker> eventMarker(const RunEvent& event) {
  // Curriculum advances (a live edit of the level is already its "param" event).
  if (event.type == "curriculum") {
    if (event.reason != "advance") return std::nullopt;
    return curriculumAdvanceMarker(static_cast<double>(event.step), event.wallTime, event.oldValue, event.newValue,
                                   event.successRate, event.windowEpisodes);
  }
  if (event.type != "param" || event.key.isEmpty()) return std::nullopt;
  EventMarker marker;
  marker.step = std::max(0.0, static_cast<double>(event.step));
  marker.wallTime = std::max(0.0, event.wallTime);
  marker.label = event.key;
  marker.tooltip = event.key + " " + event.oldValue + " → " + event.newValue;
  return marker;
}

}  // namespace dojo::widgets
