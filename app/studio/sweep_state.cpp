#include "app/studio/sweep_state.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <set>

namespace dojo::app {

QStringList SweepState::paramKeys() const {
  std::set<QString> keys;
  for (const auto& t : trials)
    for (auto it = t.params.begin(); it != t.params.end(); ++it) keys.insert(it.key());
  return QStringList(keys.begin(), keys.end());
}

const SweepTrial* SweepState::trial(int number) const {
  const auto it = std::find_if(trials.begin(), trials.end(), [&](const SweepTrial& t) { return t.number == number; });
  return it == trials.end() ? nullptr : &*it;
}

bool readSweepState(const QString& path, SweepState& state, QString& error) {
  // The file is replaced atomically by the worker program, so it is whole or absent.
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    error = QObject::tr("cannot read %1").arg(path);
    return false;
  }
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
    error = QObject::tr("%1: %2").arg(path, parse.errorString());
    return false;
  }
  const QJsonObject root = doc.object();
  SweepState out;
  out.name = root.value("name").toString();
  out.direction = root.value("direction").toString();
  out.objective = root.value("objective").toString();
  out.storage = root.value("storage").toString();
  out.budget = root.value("budget").toInt();
  out.best = root.value("best").isDouble() ? root.value("best").toInt() : -1;

  // Trials, each with its parameters and reported evaluations.
  for (const QJsonValue& item : root.value("trials").toArray()) {
    const QJsonObject t = item.toObject();
    SweepTrial trial;
    trial.number = t.value("number").toInt();
    trial.state = t.value("state").toString();
    if (t.value("value").isDouble()) trial.value = t.value("value").toDouble();
    if (t.value("duration").isDouble()) trial.duration = t.value("duration").toDouble();
    trial.params = t.value("params").toObject().toVariantMap();
    trial.runDir = t.value("run_dir").toString();
    trial.retryOf = t.value("retry_of").isDouble() ? t.value("retry_of").toInt() : -1;
    for (const QJsonValue& point : t.value("intermediate").toArray()) {
      const QJsonArray pair = point.toArray();
      if (pair.size() == 2) trial.intermediate.emplace_back(pair[0].toDouble(), pair[1].toDouble());
    }
    out.trials.push_back(std::move(trial));
  }
  std::sort(out.trials.begin(), out.trials.end(), [](const auto& a, const auto& b) { return a.number < b.number; });

  // Importances, largest first.
  const QJsonObject importances = root.value("importances").toObject();
  for (auto it = importances.begin(); it != importances.end(); ++it)
    out.importances.emplace_back(it.key(), it.value().toDouble());
  std::sort(out.importances.begin(), out.importances.end(),
            [](const auto& a, const auto& b) { return a.second > b.second; });
  state = std::move(out);
  return true;
}

std::vector<std::pair<double, double>> bestSoFar(const SweepState& state) {
  std::vector<std::pair<double, double>> out;
  const bool maximize = state.direction != "minimize";
  std::optional<double> best;
  for (const auto& t : state.trials) {
    if (t.state != "COMPLETE" || !t.value) continue;
    if (!best || (maximize ? *t.value > *best : *t.value < *best)) best = t.value;
    out.emplace_back(t.number, *best);
  }
  return out;
}

}  // namespace dojo::app
