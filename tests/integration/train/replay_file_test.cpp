// Replay files (round trip, corrupt and truncated files), the episode recorder's rules and budget
// in short cartpole sessions, and re-scoring with the recorded and with new weights.
#include "core/train/replay_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "core/base/binary_io.h"
#include "core/train/background_file_writer.h"
#include "core/train/episode_recorder.h"
#include "core/train/replay_rescore.h"
#include "core/train/session.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {

using testing::ScratchDir;

// A hand-made episode: a box and a one-triangle mesh, 3 terms, `steps` steps of varied values.
ReplayEpisode sampleEpisode(int steps = 5) {
  ReplayEpisode e;
  e.header.sceneId = "cartpole";
  e.header.algorithmId = "ppo";
  e.header.runId = "cartpole_ppo_20261213-120000";
  e.header.runStep = 4242;
  e.header.episode = 17;
  e.header.seed = 99;
  e.header.reasons = "best,worst";
  e.header.timeStepSeconds = 0.05;
  e.header.truncated = true;
  e.header.observationsNormalized = true;
  BodyVisual box{.name = "cart", .shape = BodyVisual::Shape::Box, .size = Eigen::Vector3f(0.5f, 0.3f, 0.2f)};
  BodyVisual mesh{.name = "tri", .shape = BodyVisual::Shape::Mesh};
  mesh.meshVertices = Eigen::Matrix3Xf::Random(3, 3);
  mesh.meshTriangles = Eigen::Matrix3Xi(3, 1);
  mesh.meshTriangles << 0, 1, 2;
  e.header.render.bodies = {box, mesh};
  e.header.render.cameraDistance = 4.5f;
  e.header.terms = {{"angle", "Angle", -1.0}, {"velocity", "Velocity", -0.1}, {"torque", "Torque", -0.001}};
  e.poses = Eigen::MatrixXf::Random(2 * kReplayPoseFloats, steps);
  e.observations = Eigen::MatrixXf::Random(3, steps);
  e.actions = Eigen::MatrixXf::Random(1, steps);
  e.termValues = Eigen::MatrixXd::Random(3, steps).cwiseAbs();
  e.rewards.resize(steps);
  double total = 0.0;
  for (int t = 0; t < steps; ++t) {
    double r = 0.0;
    for (int k = 0; k < 3; ++k) r += e.header.terms[static_cast<std::size_t>(k)].weight * e.termValues(k, t);
    e.rewards[t] = static_cast<float>(r);
    total += r;
  }
  e.header.recordedReturn = total;
  return e;
}

void expectSameEpisode(const ReplayEpisode& a, const ReplayEpisode& b) {
  EXPECT_EQ(a.header.sceneId, b.header.sceneId);
  EXPECT_EQ(a.header.algorithmId, b.header.algorithmId);
  EXPECT_EQ(a.header.runId, b.header.runId);
  EXPECT_EQ(a.header.runStep, b.header.runStep);
  EXPECT_EQ(a.header.episode, b.header.episode);
  EXPECT_EQ(a.header.seed, b.header.seed);
  EXPECT_EQ(a.header.reasons, b.header.reasons);
  EXPECT_EQ(a.header.timeStepSeconds, b.header.timeStepSeconds);
  EXPECT_EQ(a.header.recordedReturn, b.header.recordedReturn);
  EXPECT_EQ(a.header.truncated, b.header.truncated);
  EXPECT_EQ(a.header.terminated, b.header.terminated);
  EXPECT_EQ(a.header.observationsNormalized, b.header.observationsNormalized);
  ASSERT_EQ(a.header.render.bodies.size(), b.header.render.bodies.size());
  for (std::size_t i = 0; i < a.header.render.bodies.size(); ++i) {
    EXPECT_EQ(a.header.render.bodies[i].name, b.header.render.bodies[i].name);
    EXPECT_EQ(a.header.render.bodies[i].shape, b.header.render.bodies[i].shape);
    EXPECT_EQ(a.header.render.bodies[i].size, b.header.render.bodies[i].size);
    EXPECT_EQ(a.header.render.bodies[i].meshVertices, b.header.render.bodies[i].meshVertices);
    EXPECT_EQ(a.header.render.bodies[i].meshTriangles, b.header.render.bodies[i].meshTriangles);
  }
  EXPECT_EQ(a.header.render.cameraDistance, b.header.render.cameraDistance);
  ASSERT_EQ(a.header.terms.size(), b.header.terms.size());
  for (std::size_t k = 0; k < a.header.terms.size(); ++k) {
    EXPECT_EQ(a.header.terms[k].key, b.header.terms[k].key);
    EXPECT_EQ(a.header.terms[k].weight, b.header.terms[k].weight);
  }
  EXPECT_EQ(a.poses, b.poses);
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.termValues, b.termValues);
}

// Expects `run` to throw an InputError whose text contains every one of `parts`.
template <class F>
void expectInputError(F&& run, std::initializer_list<std::string> parts) {
  try {
    run();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ReplayFile, RoundTripsEveryField) {
  ScratchDir dir;
  const ReplayEpisode original = sampleEpisode(40);
  const std::size_t bytes = writeReplayFile(dir / "a.dreplay", original);
  EXPECT_EQ(bytes, std::filesystem::file_size(dir / "a.dreplay"));
  EXPECT_EQ(readWholeFile(dir / "a.dreplay").substr(0, 8), "DOJOREPL");
  const ReplayEpisode back = readReplayFile(dir / "a.dreplay");
  expectSameEpisode(original, back);
  EXPECT_EQ(back.steps(), 40);
  EXPECT_EQ(back.bodies(), 2);

  // Poses come back as snapshots in the stored order.
  PoseSnapshot snapshot;
  back.poseSnapshot(3, snapshot);
  ASSERT_EQ(snapshot.poses.size(), 2u);
  EXPECT_EQ(snapshot.poses[1].position.x(), original.poses(kReplayPoseFloats + 0, 3));
  EXPECT_EQ(snapshot.poses[1].orientation.w(), original.poses(kReplayPoseFloats + 3, 3));
}

TEST(ReplayFile, EmptyEpisodeRoundTrips) {
  const ReplayEpisode original = sampleEpisode(0);
  expectSameEpisode(original, decodeReplay(encodeReplay(original), "mem"));
}

TEST(ReplayFile, MissingWrongMagicAndFutureVersionAreInputErrors) {
  ScratchDir dir;
  expectInputError([&] { readReplayFile(dir / "none.dreplay"); }, {"none.dreplay", "no such file"});
  std::ofstream(dir / "text.dreplay") << "this is not a replay file at all";
  expectInputError([&] { readReplayFile(dir / "text.dreplay"); }, {"text.dreplay", "magic"});
  std::string bytes = encodeReplay(sampleEpisode());
  bytes[8] = 9;  // version field, little-endian
  expectInputError([&] { decodeReplay(bytes, "v9.dreplay"); }, {"v9.dreplay", "version 9"});
}

TEST(ReplayFile, EveryFlippedByteAndEveryTruncationIsAnInputError) {
  const std::string bytes = encodeReplay(sampleEpisode(8));
  // Truncated anywhere: refused, never a crash.
  for (std::size_t n = 0; n < bytes.size(); ++n)
    expectInputError([&] { decodeReplay(bytes.substr(0, n), "cut.dreplay"); }, {"cut.dreplay"});
  // Any payload byte changed: the checksum catches it.
  for (std::size_t i = 28; i < bytes.size(); i += 3) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    expectInputError([&] { decodeReplay(bad, "flip.dreplay"); }, {"flip.dreplay"});
  }
}

TEST(ReplayFile, ValidContainerWithBadContentNamesTheField) {
  // A correct checksum around bytes that are not zstd.
  BinaryWriter junk;
  junk.write<std::uint64_t>(100);
  junk.writeBlob("definitely not a zstd frame");
  expectInputError([&] { decodeReplay(junk.container(kReplayMagic, kReplayVersion), "junk.dreplay"); },
                   {"junk.dreplay", "payload"});
  // Shapes that disagree with the header are refused by name.
  ReplayEpisode e = sampleEpisode();
  e.termValues = Eigen::MatrixXd::Zero(2, 5);
  expectInputError([&] { validateReplay(e, "shape.dreplay"); }, {"shape.dreplay", "term_values"});
  e = sampleEpisode();
  e.poses = Eigen::MatrixXf::Zero(7, 5);
  expectInputError([&] { validateReplay(e, "poses.dreplay"); }, {"poses.dreplay", "poses"});
  e = sampleEpisode();
  e.header.render.bodies[1].meshTriangles(0, 0) = 7;
  expectInputError([&] { decodeReplay(encodeReplay(e), "mesh.dreplay"); }, {"mesh.dreplay", "render"});
}

TEST(ReplayRescore, RecordedWeightsReproduceRewardsAndNewWeightsChangeThem) {
  const ReplayEpisode e = sampleEpisode(30);
  const RescoreResult same = rescoreEpisode(e, std::map<std::string, double>{});
  EXPECT_EQ(same.oldReturn, e.header.recordedReturn);
  EXPECT_EQ(same.newReturn, e.header.recordedReturn);
  for (int t = 0; t < e.steps(); ++t) EXPECT_EQ(static_cast<float>(same.rewards[t]), e.rewards[t]);

  const RescoreResult changed = rescoreEpisode(e, {{"torque", 0.0}, {"angle", -2.0}});
  double expected = 0.0;
  for (int t = 0; t < e.steps(); ++t) expected += -2.0 * e.termValues(0, t) - 0.1 * e.termValues(1, t);
  EXPECT_NEAR(changed.newReturn, expected, 1e-12);
  EXPECT_EQ(changed.oldReturn, e.header.recordedReturn);
  expectInputError([&] { rescoreEpisode(e, {{"angel", 1.0}}); }, {"angel", "did you mean 'angle'"});
}

TEST(ReplayRescore, ParsesWeightLists) {
  const auto w = parseWeightList("alive=2,angle=-0.5", "--rescore");
  EXPECT_EQ(w.at("alive"), 2.0);
  EXPECT_EQ(w.at("angle"), -0.5);
  expectInputError([] { parseWeightList("alive", "--rescore"); }, {"--rescore", "key=weight"});
  expectInputError([] { parseWeightList("alive=x", "--rescore"); }, {"--rescore alive", "number"});
}

// ----------------------------------------------------------------------------------------------
// Recording in real sessions.

std::string recordingRun(const std::string& scene, int nEnvs, long long steps, const std::string& rules) {
  return "scene:\n  id: " + scene +
         "\n  params: {max_episode_steps: 60}\n"
         "algorithm:\n  id: ppo\n  params: {n_steps: 32, batch_size: 32, n_epochs: 2, learning_rate: 0.001}\n"
         "trainer:\n  seed: 3\n  steps: " +
         std::to_string(steps) + "\n  n_envs: " + std::to_string(nEnvs) +
         "\n  eval_every: 400\n  eval_episodes: 2\n  checkpoint_every: 400\n  log_every: 0\n" + rules;
}

void runToEnd(const std::string& yaml, const std::filesystem::path& dir) {
  Session session(testing::catalog(), testing::configFromText(testing::catalog(), yaml), dir);
  session.start();
  session.wait();
  ASSERT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
}

// metrics.csv rows of agent 0: episode → {return, length}.
std::map<long long, std::pair<double, long long>> agentZeroEpisodes(const std::filesystem::path& run) {
  std::map<long long, std::pair<double, long long>> out;
  const auto lines = testing::readLines(run / "metrics.csv");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    std::stringstream s(lines[i]);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (cells.at(3) == "0") out[std::stoll(cells.at(1))] = {std::stod(cells.at(4)), std::stoll(cells.at(5))};
  }
  return out;
}

std::map<std::string, ReplayEpisode> replaysIn(const std::filesystem::path& folder) {
  std::map<std::string, ReplayEpisode> out;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".dreplay") out[entry.path().filename().string()] = readReplayFile(entry.path());
  return out;
}

TEST(EpisodeRecorder, SessionKeepsBestWorstEveryNLatestAndEvaluations) {
  ScratchDir dir;
  runToEnd(recordingRun("cartpole", 1, 1200,
                        "  record_best: true\n  record_worst: true\n  record_every_n: 5\n  record_latest: true\n"
                        "  record_eval: true\n"),
           dir / "run");
  const auto episodes = agentZeroEpisodes(dir / "run");
  const auto replays = replaysIn(dir / "run" / "replays");
  ASSERT_GE(episodes.size(), 10u);

  // Every training replay matches its metrics.csv row: length, return, and Σ rewards.
  std::set<std::string> kinds;
  double bestReturn = -1e300, worstReturn = 1e300;
  for (const auto& [name, e] : replays) {
    kinds.insert(name.substr(name.rfind('_') + 1));
    EXPECT_EQ(e.header.sceneId, "cartpole");
    EXPECT_EQ(e.header.algorithmId, "ppo");
    EXPECT_EQ(e.header.runId, "run");
    EXPECT_EQ(e.header.timeStepSeconds, 0.02);
    EXPECT_EQ(e.bodies(), 3);
    EXPECT_EQ(e.observations.rows(), 4);
    EXPECT_EQ(e.header.terms.at(0).key, "alive");
    EXPECT_GT(e.steps(), 0);
    if (e.header.source == ReplaySource::Evaluation) {
      EXPECT_EQ(name.rfind("eval_step", 0), 0u) << name;
      continue;
    }
    const auto row = episodes.at(e.header.episode);
    EXPECT_EQ(e.header.recordedReturn, row.first) << name;
    EXPECT_EQ(e.steps(), row.second) << name;
    EXPECT_DOUBLE_EQ(e.rewards.cast<double>().sum(), row.first) << name;
    if (e.header.reasons.find("best") != std::string::npos) bestReturn = std::max(bestReturn, e.header.recordedReturn);
    if (e.header.reasons.find("worst") != std::string::npos)
      worstReturn = std::min(worstReturn, e.header.recordedReturn);
    if (name.find("_every") != std::string::npos) {
      EXPECT_EQ(e.header.episode % 5, 0) << name;
    }
  }
  EXPECT_TRUE(kinds.count("best.dreplay") && kinds.count("every.dreplay") && kinds.count("latest.dreplay") &&
              kinds.count("step0000000400.dreplay"))
      << replays.size();

  // Best and worst are the extremes of all agent-0 episodes; the latest is the last one.
  double maxReturn = -1e300, minReturn = 1e300;
  for (const auto& [id, row] : episodes) {
    maxReturn = std::max(maxReturn, row.first);
    minReturn = std::min(minReturn, row.first);
  }
  EXPECT_EQ(bestReturn, maxReturn);
  EXPECT_EQ(worstReturn, minReturn);
  // The last episode is on disk: as its latest file, or under another reason it was kept for.
  bool lastOnDisk = false;
  for (const auto& [name, e] : replays)
    lastOnDisk =
        lastOnDisk || (e.header.source == ReplaySource::Training && e.header.episode == episodes.rbegin()->first);
  EXPECT_TRUE(lastOnDisk);
  EXPECT_GT(testing::readLines(dir / "run" / "replays" / "index.jsonl").size(), replays.size() - 1);
}

TEST(EpisodeRecorder, EvaluationReplayIsTheEvaluationsFirstEpisode) {
  ScratchDir dir;
  runToEnd(recordingRun("cartpole", 2, 400, "  record_best: false\n  record_latest: false\n  record_eval: true\n"),
           dir / "run");
  const ReplayEpisode e = readReplayFile(dir / "run" / "replays" / "eval_step0000000400.dreplay");
  EXPECT_EQ(e.header.source, ReplaySource::Evaluation);
  EXPECT_EQ(e.header.runStep, 400);
  // Deterministic policy on the evaluation seed: recording twice gives the same episode.
  ScratchDir again;
  runToEnd(recordingRun("cartpole", 2, 400, "  record_best: false\n  record_latest: false\n  record_eval: true\n"),
           again / "run");
  const ReplayEpisode f = readReplayFile(again / "run" / "replays" / "eval_step0000000400.dreplay");
  EXPECT_EQ(e.observations, f.observations);
  EXPECT_EQ(e.actions, f.actions);
  // Only evaluation files were kept.
  for (const auto& [name, r] : replaysIn(dir / "run" / "replays"))
    EXPECT_EQ(r.header.source, ReplaySource::Evaluation) << name;

  // With one env and one evaluation episode, eval.csv's mean return is the recorded episode's.
  ScratchDir single;
  std::string yaml =
      recordingRun("cartpole", 1, 400, "  record_best: false\n  record_latest: false\n  record_eval: true\n");
  yaml.replace(yaml.find("eval_episodes: 2"), 16, "eval_episodes: 1");
  runToEnd(yaml, single / "run");
  const ReplayEpisode g = readReplayFile(single / "run" / "replays" / "eval_step0000000400.dreplay");
  const auto evalRows = testing::readLines(single / "run" / "eval.csv");
  ASSERT_EQ(evalRows.size(), 2u);
  const std::string meanReturn = evalRows[1].substr(
      evalRows[1].find(',') + 1, evalRows[1].find(',', evalRows[1].find(',') + 1) - evalRows[1].find(',') - 1);
  EXPECT_EQ(g.header.recordedReturn, std::stod(meanReturn));
  EXPECT_EQ(g.steps(), static_cast<int>(g.header.recordedReturn));  // cartpole earns 1 per step
}

TEST(EpisodeRecorder, RecordingOffWritesNothingAndLeavesTrainingUnchanged) {
  ScratchDir dir;
  const std::string off = "  record_best: false\n  record_latest: false\n";
  const std::string on = "  record_best: true\n  record_worst: true\n  record_every_n: 2\n  record_eval: true\n";
  runToEnd(recordingRun("cartpole", 2, 800, off), dir / "off");
  runToEnd(recordingRun("cartpole", 2, 800, on), dir / "on");
  EXPECT_FALSE(std::filesystem::exists(dir / "off" / "replays"));
  EXPECT_TRUE(std::filesystem::exists(dir / "on" / "replays"));
  EXPECT_EQ(testing::withoutWallTime(dir / "off" / "metrics.csv"),
            testing::withoutWallTime(dir / "on" / "metrics.csv"));
  EXPECT_EQ(testing::withoutWallTime(dir / "off" / "eval.csv"), testing::withoutWallTime(dir / "on" / "eval.csv"));
}

TEST(EpisodeRecorder, BudgetDeletesTheLeastValuableFilesButNeverTheCurrentBestOrWorst) {
  ScratchDir dir;
  runToEnd(recordingRun("cartpole", 1, 1200,
                        "  record_best: true\n  record_worst: true\n  record_every_n: 1\n  replay_budget_mb: 0.01\n"),
           dir / "run");
  const auto folder = dir / "run" / "replays";
  const auto replays = replaysIn(folder);
  const auto episodes = agentZeroEpisodes(dir / "run");
  double maxReturn = -1e300, minReturn = 1e300;
  for (const auto& [id, row] : episodes) {
    maxReturn = std::max(maxReturn, row.first);
    minReturn = std::min(minReturn, row.first);
  }
  // The extremes are still on disk; far fewer files than episodes remain; deletions are indexed.
  bool haveBest = false, haveWorst = false;
  std::size_t unprotectedBytes = 0;
  for (const auto& [name, e] : replays) {
    const bool best = e.header.reasons.find("best") != std::string::npos && e.header.recordedReturn == maxReturn;
    const bool worst = e.header.reasons.find("worst") != std::string::npos && e.header.recordedReturn == minReturn;
    haveBest = haveBest || best;
    haveWorst = haveWorst || worst;
    if (!best && !worst && name.find("latest") == std::string::npos)
      unprotectedBytes += std::filesystem::file_size(folder / name);
  }
  EXPECT_TRUE(haveBest);
  EXPECT_TRUE(haveWorst);
  EXPECT_LT(replays.size(), episodes.size() / 2);
  EXPECT_LE(unprotectedBytes, static_cast<std::size_t>(0.01 * 1024 * 1024));
  EXPECT_NE(readWholeFile(folder / "index.jsonl").find("\"deleted\":true"), std::string::npos);
}

TEST(EpisodeRecorder, ResumedRunKeepsTheBestThreshold) {
  ScratchDir dir;
  const std::string rules = "  record_best: true\n  record_latest: false\n";
  {
    Session session(testing::catalog(),
                    testing::configFromText(testing::catalog(), recordingRun("cartpole", 1, 2000, rules)), dir / "run");
    session.start();
    session.step(500);
    ASSERT_TRUE(testing::waitUntil([&] { return session.state().phase == SessionState::Phase::Paused; }));
    session.stop();
    session.wait();
  }
  const auto before = replaysIn(dir / "run" / "replays");
  ASSERT_FALSE(before.empty());
  double best = -1e300;
  for (const auto& [name, e] : before) best = std::max(best, e.header.recordedReturn);
  auto resumed = Session::resumeRun(testing::catalog(), dir / "run");
  resumed->start();
  resumed->wait();
  // Files written after the resume beat the best from before it.
  for (const auto& [name, e] : replaysIn(dir / "run" / "replays"))
    if (!before.count(name) && e.header.runStep > 500) {
      EXPECT_GT(e.header.recordedReturn, best) << name;
    }
}

TEST(ReplayRescore, SessionReplaysReproduceTheirRewardsExactly) {
  // Cartpole (one term) and pendulum (three weighted terms).
  for (const char* scene : {"cartpole", "pendulum"}) {
    ScratchDir dir;
    runToEnd(recordingRun(scene, 1, 400, "  record_best: true\n  record_worst: true\n"), dir / "run");
    const auto replays = replaysIn(dir / "run" / "replays");
    ASSERT_FALSE(replays.empty()) << scene;
    for (const auto& [name, e] : replays) {
      const RescoreResult same = rescoreEpisode(e, std::map<std::string, double>{});
      EXPECT_EQ(same.newReturn, e.header.recordedReturn) << scene << " " << name;
      for (int t = 0; t < e.steps(); ++t)
        ASSERT_EQ(static_cast<float>(same.rewards[t]), e.rewards[t]) << scene << " t=" << t;
      // Doubling every weight doubles the return.
      std::map<std::string, double> doubled;
      for (const auto& term : e.header.terms) doubled[term.key] = 2.0 * term.weight;
      EXPECT_NEAR(rescoreEpisode(e, doubled).newReturn, 2.0 * e.header.recordedReturn,
                  1e-9 * std::abs(e.header.recordedReturn) + 1e-12);
    }
    EXPECT_EQ(replays.begin()->second.header.timeStepSeconds, std::string(scene) == "pendulum" ? 0.05 : 0.02);
  }
}

TEST(EpisodeRecorder, SceneTimeStepComesFromItsParameters) {
  const RunConfig config = testing::configFromText(testing::catalog(), recordingRun("pendulum", 1, 100, ""));
  EXPECT_EQ(sceneTimeStepSeconds(config.scene), 0.05);
}

TEST(EpisodeRecorder, LiveWeightEditIsFlaggedAndUsedByLaterEpisodes) {
  ScratchDir dir;
  Session session(
      testing::catalog(),
      testing::configFromText(
          testing::catalog(),
          recordingRun("cartpole", 1, 1000, "  record_best: false\n  record_latest: false\n  record_every_n: 1\n")),
      dir / "run");
  session.start(true);
  session.step(301);
  ASSERT_TRUE(testing::waitUntil([&] { return session.state().steps == 301; }));
  session.submit("reward", "alive", "2");
  session.resume();
  session.wait();
  // Episodes ending before the edit: weight 1; the one spanning it: flagged; later ones: weight 2.
  int flagged = 0, before = 0, after = 0;
  for (const auto& [name, e] : replaysIn(dir / "run" / "replays")) {
    const double weight = e.header.terms.at(0).weight;
    if (e.header.weightsChanged) {
      ++flagged;
      EXPECT_EQ(weight, 2.0);
      EXPECT_GT(e.header.recordedReturn, static_cast<double>(e.steps()));  // some steps earned 2
      continue;
    }
    if (weight == 1.0) {
      ++before;
      EXPECT_LE(e.header.runStep, 301);
    } else {
      ++after;
      EXPECT_EQ(e.header.recordedReturn, 2.0 * e.steps());
      EXPECT_EQ(rescoreEpisode(e, std::map<std::string, double>{}).newReturn, e.header.recordedReturn);
    }
  }
  EXPECT_LE(flagged, 1);  // 0 only when an episode ended exactly at the edit
  EXPECT_GT(before, 0);
  EXPECT_GT(after, 0);
}

TEST(BackgroundFileWriter, RunsOperationsInOrderAndReportsFailures) {
  ScratchDir dir;
  BackgroundFileWriter writer(16);  // tiny queue: submitting waits, never drops
  for (int i = 0; i < 50; ++i) {
    writer.writeFile(dir / ("f" + std::to_string(i)), std::string(10, static_cast<char>('a' + i % 26)));
    writer.appendLine(dir / "log.txt", std::to_string(i));
    if (i % 2 == 0) writer.removeFile(dir / ("f" + std::to_string(i)));
  }
  writer.drain();
  for (int i = 0; i < 50; ++i) EXPECT_EQ(std::filesystem::exists(dir / ("f" + std::to_string(i))), i % 2 == 1) << i;
  const auto lines = testing::readLines(dir / "log.txt");
  ASSERT_EQ(lines.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(lines[static_cast<std::size_t>(i)], std::to_string(i));
  // A write into a missing folder fails on the writer thread and is rethrown once.
  writer.writeFile(dir / "missing" / "x", "bytes");
  EXPECT_THROW(writer.drain(), std::runtime_error);
  writer.writeFile(dir / "after", "ok");
  writer.drain();
  EXPECT_EQ(readWholeFile(dir / "after"), "ok");
}

}  // namespace
}  // namespace dojo::core
