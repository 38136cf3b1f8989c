#include "core/train/curriculum_schedule.h"

#include <algorithm>

#include "core/base/binary_io.h"

namespace dojo::core {
namespace {

// Layout version of save().
constexpr std::uint32_t kScheduleVersion = 1;

}  // namespace

CurriculumSchedule::CurriculumSchedule(const CurriculumSettings& settings)
    : m_settings(settings), m_level(std::clamp(settings.level, 0.0, 1.0)) {}

void CurriculumSchedule::setRule(const CurriculumSettings& settings) {
  m_settings = settings;
  trimToWindow();
}

void CurriculumSchedule::trimToWindow() {
  // The oldest flags leave first, so the window always holds the most recent episodes.
  while (static_cast<int>(m_flags.size()) > std::max(1, m_settings.window)) {
    m_successes -= m_flags.front();
    m_flags.pop_front();
  }
}

double CurriculumSchedule::successRate() const {
  return m_flags.empty() ? 0.0 : static_cast<double>(m_successes) / static_cast<double>(m_flags.size());
}

std::optional<CurriculumChange> CurriculumSchedule::addEpisode(bool success) {
  // The flag joins the window of the last `window` episodes.
  m_flags.push_back(success ? 1 : 0);
  m_successes += success ? 1 : 0;
  trimToWindow();

  // Full and strictly above the threshold: one step up (at most to 1), and the window starts over.
  if (static_cast<int>(m_flags.size()) < m_settings.window || !(successRate() > m_settings.threshold))
    return std::nullopt;
  CurriculumChange change;
  change.oldLevel = m_level;
  change.successRate = successRate();
  change.windowEpisodes = windowEpisodes();
  m_level = std::min(1.0, m_level + 1.0 / static_cast<double>(std::max(1, m_settings.steps)));
  change.newLevel = m_level;
  m_flags.clear();
  m_successes = 0;
  if (change.newLevel == change.oldLevel) return std::nullopt;
  return change;
}

CurriculumChange CurriculumSchedule::setLevel(double level) {
  CurriculumChange change;
  change.oldLevel = m_level;
  change.successRate = successRate();
  change.windowEpisodes = windowEpisodes();
  m_level = std::clamp(level, 0.0, 1.0);
  change.newLevel = m_level;
  m_flags.clear();
  m_successes = 0;
  return change;
}

void CurriculumSchedule::save(BinaryWriter& out) const {
  out.write<std::uint32_t>(kScheduleVersion);
  out.write(m_level);
  out.writeVector(std::vector<std::uint8_t>(m_flags.begin(), m_flags.end()));
}

void CurriculumSchedule::load(BinaryReader& in) {
  // Read and check everything before changing the schedule.
  if (in.read<std::uint32_t>() != kScheduleVersion) in.corrupt("curriculum state version");
  const double level = in.read<double>();
  if (!(level >= 0.0 && level <= 1.0)) in.corrupt("curriculum level outside [0, 1]");
  constexpr std::uint64_t kMaxWindow = 10'000'000;  // the window key's maximum
  const auto flags = in.readVector<std::uint8_t>(kMaxWindow);
  int successes = 0;
  for (const std::uint8_t flag : flags) {
    if (flag > 1) in.corrupt("curriculum success flag");
    successes += flag;
  }
  m_level = level;
  m_flags.assign(flags.begin(), flags.end());
  m_successes = successes;
  // A resume that shrank the window keeps the newest flags.
  trimToWindow();
}

}  // namespace dojo::core
