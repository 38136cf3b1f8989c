#include "widgets/plots/plot_settings.h"

#include <QCoreApplication>

namespace dojo::widgets {

QString xAxisModeTitle(XAxisMode mode) {
  switch (mode) {
    case XAxisMode::Episodes:
      return QCoreApplication::translate("dojo::widgets", "Episodes");
    case XAxisMode::WallTime:
      return QCoreApplication::translate("dojo::widgets", "Wall time (s)");
    case XAxisMode::Steps:
      break;
  }
  return QCoreApplication::translate("dojo::widgets", "Steps");
}

QString xAxisModeName(XAxisMode mode) {
  switch (mode) {
    case XAxisMode::Episodes:
      return QStringLiteral("episode");
    case XAxisMode::WallTime:
      return QStringLiteral("wall_time");
    case XAxisMode::Steps:
      break;
  }
  return QStringLiteral("step");
}

}  // namespace dojo::widgets
