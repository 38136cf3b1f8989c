// The studio main window on the offscreen platform: the default session trains, pauses, steps and
// stops from the toolbar; live edits reach events.jsonl and the plots; bad configs are reported.

#include <QtTest>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTemporaryDir>

#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "app/studio/session_status_controller.h"
#include "app/studio/studio_workspace.h"
#include "widgets/params/param_editor.h"
#include "widgets/params/param_field_controller.h"
#include "widgets/params/param_panel.h"
#include "widgets/plots/metric_series_model.h"

using dojo::app::MainWindow;
using dojo::app::TrainingController;
using Phase = TrainingController::Phase;

namespace {

// Generous waits: the machine is shared, but each wait ends as soon as its condition holds.
constexpr int kWaitMs = 30000;

// Points logged so far for a key of the window's current run.
std::size_t pointCount(const MainWindow& window, const char* key) {
  const auto* series = window.plotModel()->series(window.controller()->runId(), QString::fromLatin1(key));
  return series ? series->size() : 0;
}

// The whole text of a file of the current run folder.
QString runFile(const MainWindow& window, const char* name) {
  QFile file(QDir(window.controller()->runDirectory()).filePath(QString::fromLatin1(name)));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

}  // namespace

class StudioMainWindowTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> m_workspace;
  std::unique_ptr<MainWindow> m_window;
  QStringList m_messages;

 private slots:
  void init() {
    m_workspace = std::make_unique<QTemporaryDir>();
    QVERIFY(m_workspace->isValid());
    m_window = std::make_unique<MainWindow>(m_workspace->path());
    m_messages.clear();
    m_window->setMessageHook([this](const QString& title, const QString& text) { m_messages << title + "\n" + text; });
    m_window->setCloseQuestionHook([] { return true; });
    // The tests below drive cartpole + PPO (fast episodes); the default session has its own test.
    if (!QTest::currentTestFunction() || std::string(QTest::currentTestFunction()) != "opensWithTheDefaultSessionReady")
      m_window->setConfig(dojo::app::presetConfig("cartpole", "ppo"));
  }

  void cleanup() {
    m_window.reset();
    m_workspace.reset();
  }

  void opensWithTheDefaultSessionReady() {
    // The two-arm reach with the CACLA preset: one learner per hand.
    const auto& config = m_window->controller()->config();
    QCOMPARE(QString::fromStdString(config.sceneId), QStringLiteral("bimanual_reach"));
    QCOMPARE(QString::fromStdString(config.algorithmId), QStringLiteral("cacla"));
    QCOMPARE(m_window->paramPanel()->sectionKeys(), (QStringList{"scene", "algorithm", "reward", "trainer"}));
    QCOMPARE(m_window->paramPanel()->sectionTitle("algorithm"), QStringLiteral("Algorithm"));
    QCOMPARE(std::get<double>(m_window->paramPanel()->params("algorithm")->value("alpha")), 0.1);
    QVERIFY(m_window->trainAction()->isEnabled());
    QVERIFY(!m_window->pauseAction()->isEnabled());
    QVERIFY(!m_window->stopAction()->isEnabled());
    QVERIFY(!m_window->controller()->renderDescription().bodies.empty());
    QCOMPARE(m_window->controller()->phase(), Phase::Ready);
  }

  void cartpolePresetLoadsWithItsOwnValues() {
    const auto& config = m_window->controller()->config();
    QCOMPARE(QString::fromStdString(config.sceneId), QStringLiteral("cartpole"));
    QCOMPARE(QString::fromStdString(config.algorithmId), QStringLiteral("ppo"));
    // The preset's learning rate, not the spec default.
    QCOMPARE(std::get<double>(m_window->paramPanel()->params("algorithm")->value("learning_rate")), 1e-3);
  }

  void trainPauseStepStopFromTheToolbar() {
    TrainingController* controller = m_window->controller();
    m_window->trainAction()->trigger();
    QCOMPARE(controller->phase(), Phase::Running);
    QVERIFY(controller->runDirectory().startsWith(QDir(m_workspace->path()).filePath("runs")));
    QVERIFY(m_window->paramPanel()->field("algorithm", "n_steps")->isLocked());

    // Episodes arrive in the plot model.
    QTRY_VERIFY_WITH_TIMEOUT(pointCount(*m_window, "rollout/ep_return") >= 3, kWaitMs);
    QVERIFY(pointCount(*m_window, "rollout/ep_length") >= 3);
    QVERIFY(pointCount(*m_window, "reward/alive") >= 3);

    // Pause: the session waits.
    m_window->pauseAction()->trigger();
    QCOMPARE(controller->phase(), Phase::Paused);
    QTRY_VERIFY_WITH_TIMEOUT(controller->session()->state().phase == dojo::core::SessionState::Phase::Paused, kWaitMs);
    const long long before = controller->session()->state().steps;

    // Step: exactly one vectorized step (every one of the n_envs agents once).
    const long long nEnvs = controller->config().trainerConfig().nEnvs;
    m_window->stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(controller->session()->state().steps, before + nEnvs, kWaitMs);

    // Step update: one more learner update.
    const long long updates = controller->session()->state().updates;
    m_window->stepUpdateAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(controller->session()->state().updates, updates + 1, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(controller->session()->state().phase == dojo::core::SessionState::Phase::Paused, kWaitMs);

    // Stop: the run ends with a checkpoint and an "interrupted" summary; Restart fields unlock.
    m_window->stopAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(controller->phase(), Phase::Ready, kWaitMs);
    QVERIFY(!controller->isSessionActive());
    QVERIFY(runFile(*m_window, "summary.json").contains("interrupted"));
    QVERIFY(!QDir(QDir(controller->runDirectory()).filePath("checkpoints")).entryList(QDir::Files).isEmpty());
    QVERIFY(!m_window->paramPanel()->field("algorithm", "n_steps")->isLocked());
    QVERIFY(m_window->logView()->toPlainText().contains("interrupted"));
  }

  void pacedSpeedsFeedStepCommands() {
    // Real time: the tick issues step(n) commands, so the session advances while "paused" in between.
    TrainingController* controller = m_window->controller();
    m_window->speedCombo()->setCurrentIndex(static_cast<int>(dojo::app::TrainingSpeed::RealTime));
    QCOMPARE(controller->speed(), dojo::app::TrainingSpeed::RealTime);
    m_window->trainAction()->trigger();
    QCOMPARE(controller->phase(), Phase::Running);
    QTRY_VERIFY_WITH_TIMEOUT(controller->lastState().steps >= 8, kWaitMs);
    // Switching to unpaced hands over to resume(); the run keeps going and episodes arrive.
    m_window->speedCombo()->setCurrentIndex(static_cast<int>(dojo::app::TrainingSpeed::Fastest));
    QTRY_VERIFY_WITH_TIMEOUT(pointCount(*m_window, "rollout/ep_return") >= 3, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(controller->session()->state().phase == dojo::core::SessionState::Phase::Running, kWaitMs);
    m_window->stopAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(controller->phase(), Phase::Ready, kWaitMs);
  }

  void liveEditReachesEventsAndPlotMarkers() {
    m_window->trainAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(pointCount(*m_window, "rollout/ep_return") >= 1, kWaitMs);

    // Type a new learning rate into the panel as a user would.
    auto* field = m_window->paramPanel()->field("algorithm", "learning_rate");
    QVERIFY(field);
    QVERIFY(!field->isLocked());
    if (auto* edit = field->editor()->findChild<QLineEdit*>()) {
      edit->setText("0.0005");
      emit edit->editingFinished();
    } else {
      emit field->editor()->valueEntered(dojo::core::ParamValue(5e-4));
    }

    // The applied edit is in events.jsonl and is a marker "learning_rate old → new".
    QTRY_VERIFY_WITH_TIMEOUT(runFile(*m_window, "events.jsonl").contains("\"learning_rate\""), kWaitMs);
    const QString runId = m_window->controller()->runId();
    QTRY_VERIFY_WITH_TIMEOUT(!m_window->plotModel()->events(runId).empty(), kWaitMs);
    const dojo::widgets::EventMarker& marker = m_window->plotModel()->events(runId).front();
    QCOMPARE(marker.label, QStringLiteral("learning_rate"));
    QVERIFY2(marker.tooltip.contains(QString::fromUtf8("0.001 → 0.0005")), qPrintable(marker.tooltip));
    QCOMPARE(std::get<double>(m_window->controller()->config().algorithm.value("learning_rate")), 5e-4);

    // Edits made elsewhere show in the panel too.
    QVERIFY(m_window->controller()->editParam("algorithm", "learning_rate", dojo::core::ParamValue(2e-4)));
    QCOMPARE(std::get<double>(m_window->paramPanel()->params("algorithm")->value("learning_rate")), 2e-4);

    // A Restart key is refused by the controller while training, with a message in the log.
    QVERIFY(!m_window->controller()->editParam("algorithm", "n_steps", dojo::core::ParamValue(64LL)));
    QVERIFY(m_window->logView()->toPlainText().contains("n_steps"));
  }

  void corruptConfigShowsTheErrorAndKeepsTheSession() {
    const QString path = QDir(m_workspace->path()).filePath("broken.yaml");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("scene:\n  id: cartpole\nalgorithm: {id: ppo, params: {learning_rat: 0.1}}\n");
    file.close();
    QVERIFY(!m_window->openConfig(path));
    QCOMPARE(m_messages.size(), 1);
    QVERIFY2(m_messages.front().contains("broken.yaml"), qPrintable(m_messages.front()));
    QVERIFY2(m_messages.front().contains("learning_rat"), qPrintable(m_messages.front()));
    QCOMPARE(QString::fromStdString(m_window->controller()->config().sceneId), QStringLiteral("cartpole"));

    // Malformed YAML too; a missing file as well.
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("scene: [unclosed\n");
    file.close();
    QVERIFY(!m_window->openConfig(path));
    QVERIFY(!m_window->openConfig(QDir(m_workspace->path()).filePath("missing.yaml")));
    QCOMPARE(m_messages.size(), 3);
    QVERIFY(m_messages.back().contains("missing.yaml"));
    QVERIFY(m_window->trainAction()->isEnabled());
  }

  void goodConfigReplacesTheSession() {
    const QString path = QDir(m_workspace->path()).filePath("good.yaml");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(
        "scene: {id: cartpole}\nalgorithm: {id: ppo, params: {learning_rate: 2.0e-4}}\ntrainer: {steps: 5000}\n");
    file.close();
    QVERIFY(m_window->openConfig(path));
    QVERIFY(m_messages.isEmpty());
    QCOMPARE(std::get<double>(m_window->paramPanel()->params("algorithm")->value("learning_rate")), 2e-4);
    QCOMPARE(m_window->controller()->config().trainerConfig().steps, 5000LL);
  }

  void closingWhileTrainingAsksAndStops() {
    m_window->trainAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(m_window->controller()->lastState().steps > 0, kWaitMs);
    int asked = 0;
    m_window->setCloseQuestionHook([&] { return ++asked > 1; });
    // Cancel keeps the run going; Stop ends it with a checkpoint and closes.
    QVERIFY(!m_window->close());
    QCOMPARE(asked, 1);
    QVERIFY(m_window->controller()->isSessionActive());
    QVERIFY(m_window->close());
    QCOMPARE(asked, 2);
    QVERIFY(!m_window->controller()->isSessionActive());
    QVERIFY(runFile(*m_window, "summary.json").contains("interrupted"));
  }

  void newSessionDialogOffersOnlyCompatiblePairs() {
    dojo::app::NewSessionDialog dialog("cartpole", "ppo");
    QVERIFY(dialog.sceneCombo()->count() >= 1);
    QCOMPARE(dialog.algorithmCombo()->currentData().toString(), QStringLiteral("ppo"));
    // Every algorithm offered for every scene resolves to a config.
    for (int s = 0; s < dialog.sceneCombo()->count(); ++s) {
      dialog.sceneCombo()->setCurrentIndex(s);
      QVERIFY(dialog.algorithmCombo()->count() >= 1);
      for (int a = 0; a < dialog.algorithmCombo()->count(); ++a) {
        dialog.algorithmCombo()->setCurrentIndex(a);
        QVERIFY(dialog.config().has_value());
      }
    }
  }

  void workspaceComesFromTheArgumentThenTheEnvironment() {
    QCOMPARE(dojo::app::resolveWorkspace({"robodojo", "--workspace", "/tmp/a"}), QStringLiteral("/tmp/a"));
    QCOMPARE(dojo::app::resolveWorkspace({"robodojo", "--workspace=/tmp/b"}), QStringLiteral("/tmp/b"));
    qputenv("ROBODOJO_WORKSPACE", "/tmp/c");
    QCOMPARE(dojo::app::resolveWorkspace({"robodojo"}), QStringLiteral("/tmp/c"));
    qunsetenv("ROBODOJO_WORKSPACE");
    QVERIFY(dojo::app::resolveWorkspace({"robodojo"}).endsWith("RoboDojo"));
    QCOMPARE(dojo::app::formatDuration(-1.0), QString::fromUtf8("—"));
    QCOMPARE(dojo::app::formatDuration(200.0), QStringLiteral("3m 20s"));
    QVERIFY(!dojo::app::paramEventMarker("{\"type\":\"pause\",\"step\":3}").has_value());
  }
};

QTEST_MAIN(StudioMainWindowTest)
#include "studio_main_window_test.moc"
