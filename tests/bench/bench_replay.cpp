// Replay benchmark: bytes per recorded step of cartpole and pendulum replay files (zstd level 3),
// against the uncompressed arrays, and training speed with recording off vs. every episode kept.
// Prints Markdown tables; never fails on time.
#include <cstdio>
#include <string>

#include "app/app_catalog.h"
#include "bench_helpers.h"
#include "core/train/replay_file.h"
#include "core/train/run_config.h"
#include "core/train/session.h"

namespace dojo::bench {
namespace {

// Recording rules: "off", "default" (best and latest) or "all" (every episode kept).
std::string runYaml(const std::string& scene, long long steps, const std::string& mode) {
  const std::string rules = mode == "all" ? "  record_every_n: 1\n  record_worst: true\n  replay_budget_mb: 1000\n"
                            : mode == "default" ? ""
                                                : "  record_best: false\n  record_latest: false\n";
  return "scene:\n  id: " + scene +
         "\nalgorithm:\n  id: ppo\n  params: {n_steps: 256, batch_size: 64, n_epochs: 4}\n"
         "trainer:\n  seed: 1\n  steps: " +
         std::to_string(steps) + "\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n" + rules;
}

// Steps per second while training, and over the whole run including the final checkpoint and
// the wait for queued replay files to reach the disk.
struct Speed {
  double training = 0.0, wholeRun = 0.0;
};

Speed train(const std::string& yaml, const std::filesystem::path& dir) {
  core::RunConfigSources sources;
  sources.text = yaml;
  sources.textName = "bench.yaml";
  core::Session session(app::appCatalog(), core::resolveRunConfig(app::appCatalog(), sources), dir);
  const double start = nowSeconds();
  session.start();
  session.wait();
  const core::SessionState state = session.state();
  return {state.stepsPerSecond, static_cast<double>(state.steps) / (nowSeconds() - start)};
}

}  // namespace
}  // namespace dojo::bench

int main() {
  using namespace dojo;
  const long long steps = 20000;
  std::printf("## Replay files (every episode kept, %lld training steps, one env)\n\n", steps);
  bench::Table sizes(
      {"scene", "files", "recorded steps", "file bytes", "bytes/step", "raw bytes/step", "ratio", "decode µs/step"});
  struct Speeds {
    std::string scene;
    bench::Speed off, defaults, all;
  };
  std::vector<Speeds> speeds;
  for (const std::string scene : {"cartpole", "pendulum"}) {
    const auto off = bench::freshTempDir("replay_off_" + scene);
    const auto defaults = bench::freshTempDir("replay_default_" + scene);
    const auto on = bench::freshTempDir("replay_on_" + scene);
    speeds.push_back({scene, bench::train(bench::runYaml(scene, steps, "off"), off),
                      bench::train(bench::runYaml(scene, steps, "default"), defaults),
                      bench::train(bench::runYaml(scene, steps, "all"), on)});

    // Sizes of every kept file against the arrays they hold.
    long long files = 0, recorded = 0;
    double bytes = 0.0, raw = 0.0, decodeSeconds = 0.0;
    for (const auto& entry : std::filesystem::directory_iterator(on / "replays")) {
      if (entry.path().extension() != ".dreplay") continue;
      const double t0 = bench::nowSeconds();
      const core::ReplayEpisode e = core::readReplayFile(entry.path());
      decodeSeconds += bench::nowSeconds() - t0;
      ++files;
      recorded += e.steps();
      bytes += static_cast<double>(std::filesystem::file_size(entry.path()));
      raw += static_cast<double>(e.steps()) *
             (4.0 * static_cast<double>(e.poses.rows() + e.observations.rows() + e.actions.rows() + 1) +
              8.0 * static_cast<double>(e.termValues.rows()));
    }
    char perStep[32], rawPerStep[32], ratio[32], decode[32];
    std::snprintf(perStep, sizeof perStep, "%.1f", bytes / static_cast<double>(recorded));
    std::snprintf(rawPerStep, sizeof rawPerStep, "%.1f", raw / static_cast<double>(recorded));
    std::snprintf(ratio, sizeof ratio, "%.2f", raw / bytes);
    std::snprintf(decode, sizeof decode, "%.3f", 1e6 * decodeSeconds / static_cast<double>(recorded));
    sizes.row({scene, std::to_string(files), std::to_string(recorded), std::to_string(static_cast<long long>(bytes)),
               perStep, rawPerStep, ratio, decode});
    for (const auto& dir : {off, defaults, on}) std::filesystem::remove_all(dir);
  }
  std::printf(
      "\n## Training speed in steps/s: recording off, default rules (best + latest), every episode kept\n\n"
      "\"training\" is the session's running speed; \"whole run\" adds the final checkpoint and the wait for\n"
      "queued replay files to be fsynced.\n\n");
  bench::Table speedTable({"scene", "rules", "training", "vs off", "whole run"});
  for (const Speeds& s : speeds) {
    for (const auto& [name, speed] :
         {std::pair{"off", s.off}, std::pair{"default", s.defaults}, std::pair{"all", s.all}}) {
      char a[32], r[32], w[32];
      std::snprintf(a, sizeof a, "%.0f", speed.training);
      std::snprintf(r, sizeof r, "%.2f", speed.training / s.off.training);
      std::snprintf(w, sizeof w, "%.0f", speed.wholeRun);
      speedTable.row({s.scene, name, a, r, w});
    }
  }
  return 0;
}
