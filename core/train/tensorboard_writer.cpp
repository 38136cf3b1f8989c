#include "core/train/tensorboard_writer.h"

#include <unistd.h>

#include <chrono>

#include "core/base/input_error.h"
#include "core/train/tensorboard_event.h"
#include "core/train/tfrecord.h"

namespace dojo::core {
namespace {

// Seconds since the Unix epoch, as TensorBoard's wall_time.
double unixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "localhost";
  return name;
}

}  // namespace

TensorBoardWriter::TensorBoardWriter(const std::filesystem::path& runDir, RunLogSchema schema,
                                     std::vector<std::string> behaviourNames, long long resumedAtStep)
    : m_schema(std::move(schema)), m_behaviourNames(std::move(behaviourNames)) {
  // A name no earlier session of this run used.
  const double now = unixSeconds();
  const std::string base = "events.out.tfevents." + std::to_string(static_cast<long long>(now)) + "." + hostName();
  m_path = runDir / base;
  for (int n = 1; std::filesystem::exists(m_path); ++n) m_path = runDir / (base + "." + std::to_string(n));
  m_out.open(m_path, std::ios::binary | std::ios::app);
  if (!m_out) throw InputError({m_path.string(), 0, 0, "trainer.tensorboard"}, "cannot create the event file");

  // The version record first; a resumed session then marks where it continues.
  write(fileVersionEvent(now));
  if (resumedAtStep >= 0) write(sessionStartEvent(now, resumedAtStep + 1));
  m_out.flush();
}

std::string TensorBoardWriter::suffix(int behaviour) const {
  return m_behaviourNames.size() > 1 ? "/" + m_behaviourNames.at(static_cast<std::size_t>(behaviour)) : "";
}

void TensorBoardWriter::write(const std::string& eventBytes) { m_out << tfRecord(eventBytes); }

void TensorBoardWriter::episode(const EpisodeRecord& record) {
  const double now = unixSeconds();
  const std::string s = suffix(record.behaviour);
  const EpisodeSummary& e = record.summary;
  write(scalarEvent(now, record.step, "rollout/ep_return" + s, static_cast<float>(e.episodeReturn)));
  write(scalarEvent(now, record.step, "rollout/ep_length" + s, static_cast<float>(e.length)));
  if (m_schema.definesSuccess()) write(scalarEvent(now, record.step, "rollout/success" + s, e.success ? 1.0f : 0.0f));
  if (record.curriculumLevel)
    write(scalarEvent(now, record.step, "curriculum/level", static_cast<float>(*record.curriculumLevel)));
  // The behaviour's own terms, named as the metrics.csv columns.
  const std::vector<int>& columns = m_schema.termColumns(record.behaviour);
  for (std::size_t k = 0; k < columns.size() && static_cast<Eigen::Index>(k) < e.termSums.size(); ++k)
    write(scalarEvent(now, record.step, "reward/" + m_schema.rewardTerms()[static_cast<std::size_t>(columns[k])] + s,
                      static_cast<float>(e.termSums[static_cast<Eigen::Index>(k)])));
  m_out.flush();
}

void TensorBoardWriter::update(const UpdateRecord& record) {
  const double now = unixSeconds();
  for (const auto& [key, value] : record.stats)
    write(scalarEvent(now, record.step, key + suffix(record.behaviour), static_cast<float>(value)));
  m_out.flush();
}

void TensorBoardWriter::evaluation(const EvalResult& result) {
  const double now = unixSeconds();
  write(scalarEvent(now, result.step, "eval/mean_return", static_cast<float>(result.meanReturn)));
  write(scalarEvent(now, result.step, "eval/std_return", static_cast<float>(result.stdReturn)));
  write(scalarEvent(now, result.step, "eval/mean_length", static_cast<float>(result.meanLength)));
  if (result.definesSuccess)
    write(scalarEvent(now, result.step, "eval/success_rate", static_cast<float>(result.successRate)));
  m_out.flush();
}

void TensorBoardWriter::event(long long step, const std::string& type, const std::string& json) {
  write(textEvent(unixSeconds(), step, "events/" + type, json));
  m_out.flush();
}

}  // namespace dojo::core
