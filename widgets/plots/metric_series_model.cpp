#include "widgets/plots/metric_series_model.h"

#include <algorithm>

#include "widgets/plots/metric_key.h"

namespace dojo::widgets {

/// Everything the model stores for one run.
struct MetricSeriesModel::Run {
  RunInfo info;
  std::map<QString, std::unique_ptr<MetricSeries>> series;
  std::vector<EventMarker> events;
};

QColor defaultRunColour(int n) {
  // Tableau 10: distinct on white backgrounds and for common colour blindness.
  static const QColor kPalette[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
                                    QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                    QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f), QColor(0xbc, 0xbd, 0x22),
                                    QColor(0x17, 0xbe, 0xcf)};
  const int count = static_cast<int>(std::size(kPalette));
  return kPalette[((n % count) + count) % count];
}

MetricSeriesModel::MetricSeriesModel(QObject* parent) : QObject(parent) {}

MetricSeriesModel::~MetricSeriesModel() = default;

MetricSeriesModel::Run* MetricSeriesModel::findRun(const QString& runId) const {
  for (const auto& run : m_runs)
    if (run->info.id == runId) return run.get();
  return nullptr;
}

QColor MetricSeriesModel::nextPaletteColour() { return defaultRunColour(m_paletteIndex++); }

MetricSeriesModel::Run& MetricSeriesModel::ensureRun(const QString& runId) {
  if (Run* run = findRun(runId)) return *run;
  auto run = std::make_unique<Run>();
  run->info.id = runId;
  run->info.displayName = runId;
  run->info.colour = nextPaletteColour();
  m_runs.push_back(std::move(run));
  emit runsChanged();
  return *m_runs.back();
}

void MetricSeriesModel::addRun(const RunInfo& info) {
  if (info.id.isEmpty()) return;
  // New runs and updates share the same normalisation: name and colour always resolved.
  Run* run = findRun(info.id);
  const bool added = run == nullptr;
  if (added) {
    m_runs.push_back(std::make_unique<Run>());
    run = m_runs.back().get();
  }
  run->info = info;
  if (run->info.displayName.isEmpty()) run->info.displayName = info.id;
  if (!run->info.colour.isValid()) run->info.colour = nextPaletteColour();
  emit runsChanged();
}

void MetricSeriesModel::removeRun(const QString& runId) {
  const auto it = std::find_if(m_runs.begin(), m_runs.end(), [&](const auto& r) { return r->info.id == runId; });
  if (it == m_runs.end()) return;
  m_runs.erase(it);
  // A key disappears when no remaining run logs it.
  m_keys.erase(std::remove_if(m_keys.begin(), m_keys.end(),
                              [&](const QString& key) {
                                return std::none_of(m_runs.begin(), m_runs.end(),
                                                    [&](const auto& r) { return r->series.count(key) > 0; });
                              }),
               m_keys.end());
  emit runsChanged();
}

void MetricSeriesModel::setRunVisible(const QString& runId, bool visible) {
  Run* run = findRun(runId);
  if (!run || run->info.visible == visible) return;
  run->info.visible = visible;
  emit runsChanged();
}

void MetricSeriesModel::clear() {
  m_runs.clear();
  m_keys.clear();
  m_paletteIndex = 0;
  emit modelReset();
}

QStringList MetricSeriesModel::runIds() const {
  QStringList ids;
  for (const auto& run : m_runs) ids.push_back(run->info.id);
  return ids;
}

bool MetricSeriesModel::hasRun(const QString& runId) const { return findRun(runId) != nullptr; }

RunInfo MetricSeriesModel::runInfo(const QString& runId) const {
  const Run* run = findRun(runId);
  return run ? run->info : RunInfo{};
}

std::size_t MetricSeriesModel::appendBatch(const QString& runId, const QString& key,
                                           std::span<const MetricPoint> points) {
  if (runId.isEmpty() || key.isEmpty()) return 0;
  Run& run = ensureRun(runId);

  // First sight of the series (and maybe of the key across all runs).
  auto& slot = run.series[key];
  if (!slot) slot = std::make_unique<MetricSeries>();
  if (!m_keys.contains(key)) {
    m_keys.insert(std::lower_bound(m_keys.begin(), m_keys.end(), key, metricKeyLess), key);
    emit keyAdded(key);
  }

  const std::size_t kept = slot->append(points);
  if (kept > 0) emit pointsAppended(runId, key);
  return kept;
}

void MetricSeriesModel::appendBatch(const MetricBatch& batch) {
  for (const MetricBatch::KeyPoints& keyPoints : batch.series)
    appendBatch(batch.runId, keyPoints.key, keyPoints.points);
  for (const EventMarker& event : batch.events) addEvent(batch.runId, event);
}

void MetricSeriesModel::addEvent(const QString& runId, const EventMarker& marker) {
  if (runId.isEmpty()) return;
  ensureRun(runId).events.push_back(marker);
  emit eventsChanged(runId);
}

const MetricSeries* MetricSeriesModel::series(const QString& runId, const QString& key) const {
  const Run* run = findRun(runId);
  if (!run) return nullptr;
  const auto it = run->series.find(key);
  return it == run->series.end() ? nullptr : it->second.get();
}

QStringList MetricSeriesModel::keysOfRun(const QString& runId) const {
  QStringList keys;
  if (const Run* run = findRun(runId))
    for (const auto& [key, series] : run->series) keys.push_back(key);
  std::sort(keys.begin(), keys.end(), metricKeyLess);
  return keys;
}

const std::vector<EventMarker>& MetricSeriesModel::events(const QString& runId) const {
  static const std::vector<EventMarker> kNoEvents;
  const Run* run = findRun(runId);
  return run ? run->events : kNoEvents;
}

}  // namespace dojo::widgets
