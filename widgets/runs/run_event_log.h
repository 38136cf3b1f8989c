#pragma once
// RunEventLog: the events.jsonl of a run as rows for the edit timeline and markers for the plots.

#include <optional>
#include <vector>

#include <QString>
#include <QStringList>

#include "widgets/plots/metric_series_model.h"

namespace dojo::widgets {

/// One line of events.jsonl.
struct RunEvent {
  long long step = 0;      ///< The run's step counter when it happened.
  double wallTime = 0;     ///< Seconds since the run began.
  QString type;            ///< "start", "param", "pause", "resume", "stop", "finish", "fork", ...
  QString section;         ///< For "param": the config section.
  QString key;             ///< For "param": the key.
  QString oldValue;        ///< For "param": the old value as text.
  QString newValue;        ///< For "param": the new value as text.
  QString detail;          ///< Other fields as "name: value" text (checkpoint, parent, message).
  QString reason;          ///< For "curriculum": "advance" or "edit".
  QString successRate;     ///< For "curriculum": the window's success rate as text.
  QString windowEpisodes;  ///< For "curriculum": the episodes the window held.
};

/// Every readable event of a run plus what could not be read.
struct RunEventLog {
  std::vector<RunEvent> events;  ///< In file order.
  QStringList problems;          ///< "events.jsonl line N: reason" per malformed line.

  /// Reads `path`; a missing file gives an empty log, a torn last line (crash) is skipped silently.
  static RunEventLog read(const QString& path);
  /// The "param" events only: the timeline of live edits.
  std::vector<RunEvent> edits() const;
};

/// The plot marker of a "param" event (label = key, tooltip "key old → new") or of a curriculum
/// advance (a "curriculum" event with reason "advance": label "λ new", tooltip "curriculum level
/// old → new (success rate r over n episodes)"); nothing otherwise.
std::optional<EventMarker> eventMarker(const RunEvent& event);

/// The marker of a curriculum advance given its fields (shared by the file reader and the live plots).
EventMarker curriculumAdvanceMarker(double step, double wallTime, const QString& oldLevel, const QString& newLevel,
                                    const QString& successRate, const QString& windowEpisodes);

}  // namespace dojo::widgets
