#pragma once
// failWith: the one-line way a widget-side loader reports why it failed.

#include <QString>

namespace dojo::widgets {

/// Writes `message` to `*error` when the caller asked for it, and returns false (for `return failWith(...)`).
inline bool failWith(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

}  // namespace dojo::widgets
