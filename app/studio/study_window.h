#pragma once
// StudyWindow: the studio's window over one study folder (table, curves, steps to goal).

#include <QMainWindow>

class QWidget;

namespace dojo::widgets {
class StudyBrowserWidget;
}

namespace dojo::app {

class StepsToGoalPanel;

/// A StudyBrowserWidget plus, for maze studies, a "Steps to goal" tab following the selection.
/// File ▸ Open study… switches folders.
class StudyWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit StudyWindow(QWidget* parent = nullptr);

  /// Opens a study folder; false when it cannot be read (the browser shows why).
  bool openStudy(const QString& dir);
  /// The browser.
  widgets::StudyBrowserWidget* browser() const { return m_browser; }
  /// The steps-to-goal panel.
  StepsToGoalPanel* stepsToGoal() const { return m_stepsToGoal; }

 private:
  void updateStepsToGoal();

  widgets::StudyBrowserWidget* m_browser = nullptr;
  StepsToGoalPanel* m_stepsToGoal = nullptr;
};

/// Opens a StudyWindow over `dir` (asks for a folder when `dir` is empty); the window deletes
/// itself when closed. Returns it, or nullptr when the user cancelled.
StudyWindow* showStudyWindow(QWidget* parent, const QString& dir = {});

/// Opens a window with the steps-to-goal plot of one maze run folder.
QWidget* showRunStepsToGoal(QWidget* parent, const QString& runDir);

}  // namespace dojo::app
