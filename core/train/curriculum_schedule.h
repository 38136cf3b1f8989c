#pragma once
// CurriculumSchedule: the trainer's curriculum level λ and the success window that advances it.

#include <cstdint>
#include <deque>
#include <optional>

#include "core/train/curriculum_settings.h"

namespace dojo::core {

class BinaryReader;
class BinaryWriter;

/// One change of λ, as events.jsonl records it.
struct CurriculumChange {
  /// λ before and after, in [0, 1].
  double oldLevel = 0.0;
  double newLevel = 0.0;
  /// The window's success rate at the moment of the change (before it was cleared), in [0, 1].
  double successRate = 0.0;
  /// Episodes the window held at that moment.
  int windowEpisodes = 0;
};

/// The advance rule of the seed's WorkspaceCurriculum: each finished training episode adds its
/// success flag to a window of the last `window` episodes; when the window is full and its success
/// rate is strictly above `threshold`, λ ← min(1, λ + 1/steps) and the window is cleared. Single
/// threaded; the session feeds it in a fixed order (behaviour, then the order episodes end).
class CurriculumSchedule {
 public:
  /// Starts at `settings.level` with an empty window.
  explicit CurriculumSchedule(const CurriculumSettings& settings);

  /// Takes new window, threshold and steps (live edits); a smaller window keeps its newest flags.
  void setRule(const CurriculumSettings& settings);
  /// Adds one episode's success flag; returns the change when λ advanced.
  std::optional<CurriculumChange> addEpisode(bool success);
  /// Sets λ (clamped to [0, 1]) and clears the window, whose flags were earned at the old level.
  CurriculumChange setLevel(double level);

  /// The current level λ.
  double level() const { return m_level; }
  /// Episodes in the window now.
  int windowEpisodes() const { return static_cast<int>(m_flags.size()); }
  /// Successes in the window over its episodes (0 when empty).
  double successRate() const;

  /// Writes λ and the window (the rule comes from the config, which checkpoints store anyway).
  void save(BinaryWriter& out) const;
  /// Restores save() (a window larger than the rule's keeps its newest flags); throws InputError on
  /// malformed data.
  void load(BinaryReader& in);

 private:
  void trimToWindow();

  CurriculumSettings m_settings;
  double m_level = 0.0;
  std::deque<std::uint8_t> m_flags;
  int m_successes = 0;
};

}  // namespace dojo::core
