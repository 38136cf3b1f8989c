// Learning benchmark: each preset trained with five fixed seeds through the real Session, judged
// by the deterministic-policy evaluations the trainer runs (trainer.eval_every). A seed passes
// when an evaluation within the step budget reaches the goal. Prints one Markdown table; the
// goals come from the foundation issue (and RL Baselines3 Zoo's published results).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/app_catalog.h"
#include "bench_helpers.h"
#include "core/train/session.h"

namespace dojo::bench {
namespace {

// Remembers every evaluation of a run.
class EvalRecorder : public core::SessionCallback {
 public:
  void onEvaluation(const core::EvalResult& result, bool) override { results.push_back(result); }
  std::vector<core::EvalResult> results;
};

struct Case {
  std::string scene, algo;
  long long steps;
  double goal;
  int evalEpisodes;
  long long evalEvery;
  int seedsNeeded;
};

struct SeedResult {
  double best = -1e300, last = -1e300;
  long long firstPassStep = -1;
  double seconds = 0.0;
};

SeedResult trainSeed(const Case& c, int seed) {
  core::RunConfigSources sources;
  sources.sceneId = c.scene;
  sources.algorithmId = c.algo;
  sources.presetDir = std::string(DOJO_SOURCE_DIR) + "/resources/configs";
  sources.overrides = {core::parseOverride("trainer.seed=" + std::to_string(seed)),
                       core::parseOverride("trainer.steps=" + std::to_string(c.steps)),
                       core::parseOverride("trainer.eval_every=" + std::to_string(c.evalEvery)),
                       core::parseOverride("trainer.eval_episodes=" + std::to_string(c.evalEpisodes)),
                       core::parseOverride("trainer.checkpoint_every=0"),
                       core::parseOverride("trainer.log_every=0")};
  const auto dir = freshTempDir(c.scene + "_" + c.algo + "_" + std::to_string(seed));
  EvalRecorder recorder;
  SeedResult out;
  const double start = nowSeconds();
  {
    core::Session session(app::appCatalog(), core::resolveRunConfig(app::appCatalog(), sources), dir);
    session.addCallback(&recorder);
    session.start();
    session.wait();
  }
  out.seconds = nowSeconds() - start;
  for (const auto& r : recorder.results) {
    out.best = std::max(out.best, r.meanReturn);
    if (out.firstPassStep < 0 && r.meanReturn >= c.goal) out.firstPassStep = r.step;
  }
  if (!recorder.results.empty()) out.last = recorder.results.back().meanReturn;
  std::filesystem::remove_all(dir);
  return out;
}

}  // namespace
}  // namespace dojo::bench

int main(int argc, char** argv) {
  using namespace dojo::bench;
  const std::vector<Case> cases = {
      {"cartpole", "ppo", 100000, 475.0, 20, 10000, 4},
      {"cartpole", "dqn", 50000, 475.0, 20, 5000, 3},
      {"pendulum", "sac", 20000, -200.0, 10, 2000, 4},
  };
  const std::string only = argc > 1 ? argv[1] : "";
  std::printf("\n## Learning (5 seeds each; evaluation with the deterministic policy)\n\n");
  Table table({"preset", "budget (steps)", "goal", "seed", "first step at goal", "best eval", "last eval", "wall s"});
  std::vector<std::string> verdicts;
  for (const auto& c : cases) {
    if (!only.empty() && only != c.algo) continue;
    int passed = 0;
    for (int seed = 1; seed <= 5; ++seed) {
      const SeedResult r = trainSeed(c, seed);
      passed += r.firstPassStep >= 0;
      table.row({c.scene + "/" + c.algo, std::to_string(c.steps), format("%.0f", c.goal), std::to_string(seed),
                 r.firstPassStep >= 0 ? std::to_string(r.firstPassStep) : "not reached", format("%.1f", r.best),
                 format("%.1f", r.last), format("%.1f", r.seconds)});
    }
    verdicts.push_back(format("%s/%s: %d of 5 seeds reached the goal (needed %d)", c.scene.c_str(), c.algo.c_str(),
                              passed, c.seedsNeeded));
  }
  std::printf("\n");
  for (const auto& v : verdicts) std::printf("- %s\n", v.c_str());
  return 0;
}
