#include "widgets/plots/metric_key.h"

#include <QStringList>

namespace dojo::widgets {

namespace {
// The well-known groups in the order the panel shows them.
const QStringList& knownGroups() {
  static const QStringList groups{QStringLiteral("rollout"), QStringLiteral("reward"), QStringLiteral("train"),
                                  QStringLiteral("eval")};
  return groups;
}

// Rank of a group: known groups first, everything else after them.
int groupRank(const QString& group) {
  const int index = static_cast<int>(knownGroups().indexOf(group));
  return index >= 0 ? index : static_cast<int>(knownGroups().size());
}
}  // namespace

QString metricGroup(const QString& key) {
  const qsizetype slash = key.indexOf(QLatin1Char('/'));
  return slash > 0 ? key.left(slash) : QStringLiteral("other");
}

QString metricLeaf(const QString& key) {
  const qsizetype slash = key.indexOf(QLatin1Char('/'));
  return slash >= 0 ? key.mid(slash + 1) : key;
}

QString metricGroupTitle(const QString& group) {
  if (group.isEmpty()) return group;
  return group.left(1).toUpper() + group.mid(1);
}

bool metricGroupLess(const QString& a, const QString& b) {
  const int ra = groupRank(a);
  const int rb = groupRank(b);
  if (ra != rb) return ra < rb;
  return a < b;
}

bool metricKeyLess(const QString& a, const QString& b) {
  const QString ga = metricGroup(a);
  const QString gb = metricGroup(b);
  if (ga != gb) return metricGroupLess(ga, gb);
  return a < b;
}

QString metricFileStem(const QString& key) {
  QString stem = key;
  for (QChar& c : stem) {
    const bool keep = (c >= QLatin1Char('a') && c <= QLatin1Char('z')) ||
                      (c >= QLatin1Char('A') && c <= QLatin1Char('Z')) ||
                      (c >= QLatin1Char('0') && c <= QLatin1Char('9')) || c == QLatin1Char('.') ||
                      c == QLatin1Char('_') || c == QLatin1Char('-');
    if (!keep) c = QLatin1Char('_');
  }
  return stem.isEmpty() ? QStringLiteral("metric") : stem;
}

}  // namespace dojo::widgets
