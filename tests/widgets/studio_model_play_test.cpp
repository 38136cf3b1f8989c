// File ▸ Open model… then Play (offscreen): the shipped LunarLander PPO model plays in its scene
// through the session toolbar — Step moves the episode's return, Play runs episodes into the plots,
// Pause, Restart (back to episode 1, the same episodes again) and Stop work — and nothing is
// written to the workspace unless Record is on (then replays only). A model opened for a scene
// whose spaces differ shows the CLI's message and leaves the studio as it was.
#include <QtTest>

#include <QAction>
#include <QComboBox>
#include <QDirIterator>
#include <QTemporaryDir>

#include "app/studio/main_window.h"
#include "app/studio/model_play_controller.h"
#include "app/studio/session_actions_controller.h"
#include "core/base/resource_dir.h"
#include "widgets/params/param_panel.h"
#include "widgets/plots/metric_series_model.h"

using dojo::app::TrainingController;

namespace {

constexpr int kWaitMs = 60000;

QString landerModel() {
  return QString::fromStdString((dojo::core::resourceDir() / "models" / "lunar_lander_ppo.json").string());
}

// Every file under `folder`, relative to it.
QStringList filesUnder(const QString& folder) {
  QStringList files;
  QDirIterator it(folder, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
  while (it.hasNext()) files << QDir(folder).relativeFilePath(it.next());
  return files;
}

}  // namespace

class StudioModelPlayTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    QVERIFY(m_workspace.isValid());
    m_window = std::make_unique<dojo::app::MainWindow>(m_workspace.path());
    m_window->setMessageHook([this](const QString& title, const QString& text) { m_messages << title + ": " + text; });
    m_window->setCloseQuestionHook([] { return true; });
    m_messages.clear();
  }
  void cleanup() {
    m_window->controller()->stopAndWait();
    m_window.reset();
  }

  void shippedModelPlaysInItsScene() {
    dojo::app::ModelPlayController* play = m_window->modelPlay();
    TrainingController* controller = m_window->controller();
    const QStringList before = filesUnder(m_workspace.path());
    QVERIFY(play->openModel(landerModel()));
    QVERIFY(m_messages.isEmpty());
    QVERIFY(controller->isPlaying());
    QCOMPARE(play->sceneId(), QString("lunar_lander"));
    QCOMPARE(QString::fromStdString(controller->config().sceneId), QString("lunar_lander"));
    QCOMPARE(m_window->trainAction()->text(), QString("Play"));
    QVERIFY(!m_window->stepUpdateAction()->isEnabled());
    QVERIFY(play->restartAction()->isEnabled());
    QVERIFY(!controller->renderDescription().bodies.empty());
    // The parameters show the scene, reward and trainer, not the algorithm the model was trained with.
    QVERIFY(m_window->paramPanel()->params("scene") != nullptr);
    QVERIFY(m_window->paramPanel()->params("algorithm") == nullptr);

    // Step: one env step each (the session takes a step command queued during another as its
    // budget, so each is awaited); the return of the episode under way moves.
    for (long long i = 1; i <= 30; ++i) {
      m_window->stepAction()->trigger();
      QTRY_COMPARE_WITH_TIMEOUT(controller->session()->state().steps, i, kWaitMs);
      QTRY_VERIFY_WITH_TIMEOUT(controller->session()->state().phase == dojo::core::SessionState::Phase::Paused,
                               kWaitMs);
    }
    QTRY_COMPARE_WITH_TIMEOUT(play->tally().episodeSteps, 30LL, kWaitMs);
    QVERIFY(play->tally().episodeReturn != 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(play->statusText().contains("episode 1, step 30"), kWaitMs);

    // Play at full speed: episodes end, land, and their returns reach the plots under the play's name.
    m_window->speedCombo()->setCurrentIndex(static_cast<int>(dojo::app::TrainingSpeed::Fastest));
    m_window->trainAction()->trigger();
    QCOMPARE(controller->phase(), TrainingController::Phase::Running);
    QTRY_VERIFY_WITH_TIMEOUT(play->tally().finishedEpisodes >= 3, kWaitMs);
    m_window->pauseAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(controller->session()->state().phase == dojo::core::SessionState::Phase::Paused, kWaitMs);
    const dojo::core::EpisodeTallyState played = play->tally();
    QVERIFY(played.lastReturn.has_value());
    QVERIFY2(played.meanReturn > 100.0, qPrintable(QString::number(played.meanReturn)));
    QCOMPARE(controller->session()->state().updates, 0LL);
    const auto* returns = m_window->plotModel()->series(controller->runId(), "rollout/ep_return");
    QVERIFY(returns != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(static_cast<long long>(returns->size()) >= 3, kWaitMs);
    const double firstReturn = returns->values().front();
    QTRY_VERIFY_WITH_TIMEOUT(play->statusText().contains("last"), kWaitMs);

    // Restart: episode 1 again, the same first episode.
    play->restartAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(controller->session()->state().steps == 0, kWaitMs);
    QCOMPARE(play->tally().finishedEpisodes, 0LL);
    m_window->trainAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(play->tally().finishedEpisodes >= 1, kWaitMs);
    m_window->stopAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(controller->phase(), TrainingController::Phase::Ready, kWaitMs);
    const auto* again = m_window->plotModel()->series(controller->runId(), "rollout/ep_return");
    QVERIFY(again != nullptr && again->size() >= 1);
    QCOMPARE(again->values().front(), firstReturn);

    // Nothing was written: no run folder, no recording.
    QCOMPARE(filesUnder(m_workspace.path()), before);
    QVERIFY(m_messages.isEmpty());
  }

  void recordKeepsReplaysOnly() {
    dojo::app::ModelPlayController* play = m_window->modelPlay();
    TrainingController* controller = m_window->controller();
    const QStringList before = filesUnder(m_workspace.path());
    QVERIFY(play->openModel(landerModel()));
    play->recordAction()->setChecked(true);
    m_window->speedCombo()->setCurrentIndex(static_cast<int>(dojo::app::TrainingSpeed::Fastest));
    m_window->trainAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(play->tally().finishedEpisodes >= 3, kWaitMs);
    controller->stopAndWait();

    // Only replays (and their index) appeared, in this play's recording folder.
    QStringList added = filesUnder(m_workspace.path());
    for (const QString& f : before) added.removeAll(f);
    QVERIFY(!added.isEmpty());
    const QString folder = QDir(m_workspace.path()).relativeFilePath(play->recordingFolder());
    int replays = 0;
    for (const QString& f : added) {
      QVERIFY2(f.startsWith(folder + "/replays/"), qPrintable(f));
      if (f.endsWith(".dreplay")) ++replays;
    }
    QVERIFY(replays >= 2);
  }

  void wrongSceneIsRefusedWithTheClisMessage() {
    TrainingController* controller = m_window->controller();
    const std::string sceneBefore = controller->config().sceneId;
    QVERIFY(!m_window->modelPlay()->openModel(landerModel(), "cartpole"));
    QCOMPARE(m_messages.size(), 1);
    // The wording of `robodojo eval --model ... --scene cartpole`.
    QVERIFY2(m_messages[0].contains("Cannot play the model"), qPrintable(m_messages[0]));
    QVERIFY2(m_messages[0].contains("the model (trained on 'lunar_lander')"), qPrintable(m_messages[0]));
    QVERIFY2(m_messages[0].contains("but scene 'cartpole'"), qPrintable(m_messages[0]));
    QVERIFY(!controller->isPlaying());
    QCOMPARE(controller->config().sceneId, sceneBefore);
    QCOMPARE(m_window->trainAction()->text(), QString("Train"));

    // A file that is no model at all is refused the same way.
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.json");
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"format\": 1}\n");
    file.close();
    QVERIFY(!m_window->modelPlay()->openModel(bad));
    QCOMPARE(m_messages.size(), 2);
    QVERIFY(m_messages[1].contains(bad));
    QVERIFY(!controller->isPlaying());
  }

  void newConfigLeavesPlayMode() {
    QVERIFY(m_window->modelPlay()->openModel(landerModel()));
    QVERIFY(m_window->controller()->isPlaying());
    m_window->setConfig(m_window->controller()->config());
    QVERIFY(!m_window->controller()->isPlaying());
    QCOMPARE(m_window->trainAction()->text(), QString("Train"));
    QVERIFY(!m_window->modelPlay()->restartAction()->isEnabled());
    QVERIFY(m_window->paramPanel()->params("algorithm") != nullptr);
  }

 private:
  QTemporaryDir m_workspace;
  std::unique_ptr<dojo::app::MainWindow> m_window;
  QStringList m_messages;
};

QTEST_MAIN(StudioModelPlayTest)
#include "studio_model_play_test.moc"
