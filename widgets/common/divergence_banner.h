#pragma once
// DivergenceBanner: the strip over the studio's central view that says a run diverged (which
// statistic, at which step) and offers to fork it from its last good checkpoint.

#include <QFrame>

class QLabel;
class QPushButton;

namespace dojo::widgets {

/// A hidden-by-default warning strip: a message and two buttons, "Fork from last good checkpoint…"
/// (emits forkRequested; disabled when there is no checkpoint) and "Dismiss" (hides it).
class DivergenceBanner : public QFrame {
  Q_OBJECT

 public:
  explicit DivergenceBanner(QWidget* parent = nullptr);

  /// Shows the banner with `message` (the guard's one line); `canFork` enables the fork button.
  void showDivergence(const QString& message, bool canFork);
  /// The shown message.
  QString message() const;
  /// The fork button (tests click it).
  QPushButton* forkButton() const { return m_fork; }
  /// The dismiss button.
  QPushButton* dismissButton() const { return m_dismiss; }

 signals:
  /// The user asked to fork the run from its last good checkpoint.
  void forkRequested();

 private:
  QLabel* m_text = nullptr;
  QPushButton* m_fork = nullptr;
  QPushButton* m_dismiss = nullptr;
};

}  // namespace dojo::widgets
