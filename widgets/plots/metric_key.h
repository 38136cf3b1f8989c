#pragma once

#include <QString>

namespace dojo::widgets {

/// The namespace of a metric key ("rollout/ep_return" → "rollout"); "other" when there is none.
QString metricGroup(const QString& key);

/// The part of a key after its namespace ("reward/alive" → "alive"); the whole key if none.
QString metricLeaf(const QString& key);

/// Display title of a group ("rollout" → "Rollout").
QString metricGroupTitle(const QString& group);

/// Display order of groups: rollout, reward, train, eval, then the rest alphabetically.
bool metricGroupLess(const QString& a, const QString& b);

/// Display order of keys: by group (metricGroupLess), then by name.
bool metricKeyLess(const QString& a, const QString& b);

/// A file name stem for a key: every character outside [A-Za-z0-9._-] becomes '_'.
QString metricFileStem(const QString& key);

}  // namespace dojo::widgets
