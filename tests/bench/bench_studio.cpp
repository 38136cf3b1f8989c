// Benchmark: the studio while it trains.
//
// 1. Training speed: the cartpole + PPO preset trained by a headless core::Session and by the
//    studio (MainWindow + TrainingController, the GUI taking metric batches and poses at 30 Hz),
//    alternating, each timed wall-clock from start to finish; the ratio studio / headless is
//    the figure (goal ≥ 0.80).
// 2. Viewport frame rate while training, for cartpole and the scene with the most bodies: frames
//    painted per second (the viewport's own counter, averaged over a few seconds), as the studio
//    drives it (a repaint per new pose snapshot, ≤ 30 Hz) and unthrottled (a repaint requested
//    on every event-loop turn, the most the renderer manages while the learner runs).
// 3. Under Xvfb the viewport is drawn by software OpenGL (llvmpipe) on the same cores as the
//    learner, so (1) is also run with the window never shown, which separates that cost.
// Run under Xvfb for the viewport figures (ctest does); on the offscreen platform only (1) runs.
// Environment: DOJO_BENCH_STEPS (default 200000) steps per training run.

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdlib>
#include <ctime>

#include "app/app_catalog.h"
#include "app/studio/main_window.h"
#include "app/studio/new_session_dialog.h"
#include "core/train/run_env.h"
#include "core/train/session.h"
#include "tests/bench/bench_helpers.h"
#include "widgets/viewport/viewport_widget.h"

using dojo::app::MainWindow;
using dojo::app::TrainingController;
using namespace dojo::bench;

namespace {

// The preset with `steps` total steps; evaluation and checkpoints as the preset has them.
dojo::core::RunConfig benchConfig(const std::string& scene, const std::string& algorithm, long long steps) {
  dojo::core::RunConfig config = dojo::app::presetConfig(scene, algorithm);
  dojo::core::applyOverride(config, {"trainer.steps", std::to_string(steps)});
  return config;
}

// Steps per second of a headless session.
double headlessRate(const dojo::core::RunConfig& config, const std::filesystem::path& dir) {
  dojo::core::Session session(dojo::app::appCatalog(), config, dir);
  const double start = nowSeconds();
  session.start();
  session.wait();
  return static_cast<double>(session.state().steps) / (nowSeconds() - start);
}

// CPU seconds used by the calling thread so far.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Steps per second of the same config trained from the studio's Train button; `guiLoad` gets the
// GUI thread's CPU seconds per wall-clock second meanwhile.
double studioRate(const dojo::core::RunConfig& config, const QString& workspace, bool show, double& guiLoad) {
  MainWindow window(workspace);
  window.setCloseQuestionHook([] { return true; });
  window.resize(1280, 800);
  if (show) window.show();
  window.setConfig(config);
  QApplication::processEvents();
  // The event loop sleeps between events as the studio's own does (no polling).
  QEventLoop loop;
  QObject::connect(window.controller(), &TrainingController::phaseChanged, &loop, [&] {
    if (window.controller()->phase() == TrainingController::Phase::Ready) loop.quit();
  });
  const double start = nowSeconds();
  const double cpuStart = threadCpuSeconds();
  window.trainAction()->trigger();
  loop.exec();
  const double seconds = nowSeconds() - start;
  guiLoad = (threadCpuSeconds() - cpuStart) / seconds;
  return static_cast<double>(window.controller()->lastState().steps) / seconds;
}

// Frames the viewport swaps per second over `seconds` while `config` trains (unthrottled: a
// repaint is requested on every event-loop turn).
double viewportFps(const dojo::core::RunConfig& config, const QString& workspace, bool unthrottled, double seconds) {
  MainWindow window(workspace);
  window.setCloseQuestionHook([] { return true; });
  window.resize(1280, 800);
  window.show();
  window.setConfig(config);
  QEventLoop loop;
  QTimer::singleShot(300, &loop, &QEventLoop::quit);
  loop.exec();
  // The viewport's own counter (paintGL calls over the last second), sampled once a second.
  QTimer kick;
  kick.setInterval(0);
  QObject::connect(&kick, &QTimer::timeout, window.viewport(), qOverload<>(&QWidget::update));
  if (unthrottled) kick.start();
  window.trainAction()->trigger();
  std::vector<double> samples;
  QTimer sampler;
  sampler.setInterval(1000);
  QObject::connect(&sampler, &QTimer::timeout, [&] { samples.push_back(window.viewport()->fps()); });
  sampler.start();
  QTimer::singleShot(static_cast<int>(seconds * 1000.0) + 100, &loop, &QEventLoop::quit);
  loop.exec();
  // The first second includes the start of training; the rest are averaged.
  double sum = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) sum += samples[i];
  const double fps = samples.size() > 1 ? sum / static_cast<double>(samples.size() - 1) : 0.0;
  kick.stop();
  window.controller()->stopAndWait();
  return fps;
}

// The registered scene whose render description has the most bodies (with its preset algorithm).
std::pair<std::string, std::size_t> heaviestScene() {
  std::pair<std::string, std::size_t> best{"cartpole", 0};
  for (const dojo::core::SceneEntry& scene : dojo::app::appCatalog().scenes.entries()) {
    try {
      const auto env = dojo::core::makeRunEnv(dojo::app::appCatalog(), dojo::app::presetConfig(scene.id, ""));
      const std::size_t bodies = env->renderDescription().bodies.size();
      if (bodies > best.second) best = {scene.id, bodies};
    } catch (const std::exception&) {
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  const bool gl = QGuiApplication::platformName() != "offscreen" && QGuiApplication::platformName() != "minimal";
  const long long steps = std::getenv("DOJO_BENCH_STEPS") ? std::atoll(std::getenv("DOJO_BENCH_STEPS")) : 200000;
  QTemporaryDir workspace;
  const auto headlessDir = freshTempDir("studio_headless");

  // (1) Training speed, alternating headless and studio runs of one config; the best of each.
  std::printf("# bench_studio: platform %s, %lld steps per run\n\n", qPrintable(QGuiApplication::platformName()),
              steps);
  const dojo::core::RunConfig config = benchConfig("cartpole", "ppo", steps);
  std::vector<double> headless, studio, hidden, guiLoad(2), hiddenLoad(2);
  for (int repeat = 0; repeat < 2; ++repeat) {
    const auto r = static_cast<std::size_t>(repeat);
    headless.push_back(headlessRate(config, headlessDir / ("run" + std::to_string(repeat))));
    studio.push_back(studioRate(config, workspace.path(), gl, guiLoad[r]));
    if (gl) hidden.push_back(studioRate(config, workspace.path(), false, hiddenLoad[r]));
  }
  const double h = *std::max_element(headless.begin(), headless.end());
  const double s = *std::max_element(studio.begin(), studio.end());
  Table speed({"training (cartpole PPO, fastest)", "steps/s run 1", "steps/s run 2", "best"});
  speed.row({"headless Session", format("%.0f", headless[0]), format("%.0f", headless[1]), format("%.0f", h)});
  speed.row({gl ? "studio (window shown, 30 Hz poses)" : "studio (offscreen, 30 Hz poses)", format("%.0f", studio[0]),
             format("%.0f", studio[1]), format("%.0f", s)});
  speed.row(
      {"GUI thread CPU while the studio trains (cores)", format("%.2f", guiLoad[0]), format("%.2f", guiLoad[1]), ""});
  speed.row({"ratio studio / headless (goal >= 0.80)", "", "", format("%.3f", s / h)});
  if (gl) {
    // The same studio with its window never shown: everything but drawing (GL, plots) on screen.
    const double best = *std::max_element(hidden.begin(), hidden.end());
    speed.row({"studio, window not shown (no drawing)", format("%.0f", hidden[0]), format("%.0f", hidden[1]),
               format("%.0f", best)});
    speed.row({"ratio without drawing", "", "", format("%.3f", best / h)});
  }
  std::printf("\n");

  // (2) Viewport frame rate while training.
  if (!gl) {
    std::printf("viewport FPS: skipped (needs a display; run under xvfb-run)\n");
  } else {
    const auto [heavy, bodies] = heaviestScene();
    Table fps({"viewport while training", "bodies", "FPS (studio, poses at <= 30 Hz)", "FPS (unthrottled)"});
    for (const std::string& scene : {std::string("cartpole"), heavy}) {
      const dojo::core::RunConfig sceneConfig = benchConfig(scene, "", 10000000);
      const auto env = dojo::core::makeRunEnv(dojo::app::appCatalog(), sceneConfig);
      const double paced = viewportFps(sceneConfig, workspace.path(), false, 4.0);
      const double free = viewportFps(sceneConfig, workspace.path(), true, 4.0);
      fps.row({scene + " / " + sceneConfig.algorithmId, std::to_string(env->renderDescription().bodies.size()),
               format("%.1f", paced), format("%.1f", free)});
      if (scene == heavy) break;
    }
  }
  std::filesystem::remove_all(headlessDir);
  return 0;
}
