// Camera frames in replays: depth quantization, the version 2 camera section (round trip, bounds),
// version 1 files still loading, and a session that records what the camera_counting scene's camera
// saw at every step (and nothing with trainer.record_cameras off).
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/binary_io.h"
#include "core/train/replay_file.h"
#include "core/train/run_env.h"
#include "core/train/session.h"
#include "tests/core/train/test_scene_catalog.h"
#include "tests/core/train/train_test_support.h"

namespace dojo::core {
namespace {

using testing::CameraCountingEnv;
using testing::ScratchDir;
using testing::testSceneCatalog;

TEST(ReplayCamera, EveryLayerOfTheRunEnvHandsOutAgentZerosFrames) {
  // VecNormalize over VecEnv over TimeLimitEnv over the scene: each forwards cameraFrames.
  const RunConfig config =
      testing::configFromText(testSceneCatalog(),
                              "scene: {id: camera_counting}\nalgorithm: {id: ppo}\n"
                              "trainer: {n_envs: 2, normalize_observation: true, normalize_reward: true}\n");
  const auto env = makeRunEnv(testSceneCatalog(), config);
  env->reset(1);
  env->batch(0).actions.setZero();
  env->step();
  std::vector<CameraFrame> frames;
  env->cameraFrames(frames);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].name, "front");
  EXPECT_FLOAT_EQ(frames[0].depth[0], CameraCountingEnv::cameraDepth(0, 1));
}

TEST(ReplayCamera, DepthQuantizationIsWithinOneStep) {
  const float step = (4.0f - 0.1f) / 65535.0f;
  for (float d : {0.1f, 0.1234f, 1.0f, 2.71828f, 3.999f, 4.0f})
    EXPECT_NEAR(dequantizeDepth(quantizeDepth(d, 0.1f, 4.0f), 0.1f, 4.0f), d, step) << d;
  EXPECT_EQ(quantizeDepth(0.0f, 0.1f, 4.0f), 0);  // nearer than near: near
  EXPECT_EQ(quantizeDepth(9.0f, 0.1f, 4.0f), 65535);
  EXPECT_EQ(quantizeDepth(NAN, 0.1f, 4.0f), 65535);
}

// A two-step episode with one 3×2 camera (depth, RGB, mask) and one 2×1 depth-only camera.
ReplayEpisode episodeWithCameras() {
  ReplayEpisode e;
  e.header.sceneId = "camera_counting";
  e.header.render.bodies.push_back({.name = "box"});
  e.poses = Eigen::MatrixXf::Zero(kReplayPoseFloats, 2);
  e.observations = Eigen::MatrixXf::Zero(1, 2);
  e.actions = Eigen::MatrixXf::Zero(1, 2);
  e.rewards = Eigen::VectorXf::Zero(2);
  e.termValues = Eigen::MatrixXd::Zero(0, 2);
  CameraFrame a{.name = "front", .width = 3, .height = 2, .nearPlane = 0.1f, .farPlane = 4.0f};
  a.depth = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 4.0f};
  a.rgb.assign(18, 0);
  for (int i = 0; i < 18; ++i) a.rgb[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i * 13);
  a.mask = {0, 0, 1, 1, 2, -1};
  CameraFrame b{.name = "wrist", .width = 2, .height = 1, .nearPlane = 0.01f, .farPlane = 1.0f, .depth = {0.2f, 0.9f}};
  for (const CameraFrame& frame : {a, b}) {
    ReplayCameraTrack track = ReplayCameraTrack::layoutOf(frame);
    track.reserveSteps(2);
    track.store(0, frame);
    CameraFrame later = frame;
    for (float& d : later.depth) d = std::min(frame.farPlane, d + 0.125f);
    track.store(1, later);
    e.cameras.push_back(track);
  }
  return e;
}

TEST(ReplayCamera, RoundTripKeepsEveryImage) {
  const ReplayEpisode written = episodeWithCameras();
  const ReplayEpisode read = decodeReplay(encodeReplay(written), "mem.dreplay");
  ASSERT_EQ(read.cameras.size(), 2u);
  std::vector<CameraFrame> frames;
  read.cameraFrames(1, frames);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].name, "front");
  EXPECT_EQ(frames[0].width, 3);
  EXPECT_EQ(frames[0].height, 2);
  EXPECT_FLOAT_EQ(frames[0].nearPlane, 0.1f);
  EXPECT_NEAR(frames[0].depth[0], 0.625f, 1e-4f);
  EXPECT_NEAR(frames[0].depth[5], 4.0f, 1e-4f);
  EXPECT_EQ(frames[0].rgb.size(), 18u);
  EXPECT_EQ(frames[0].rgb[17], static_cast<std::uint8_t>(17 * 13));
  EXPECT_EQ(frames[0].mask, (std::vector<std::int32_t>{0, 0, 1, 1, 2, -1}));
  EXPECT_EQ(frames[1].name, "wrist");
  EXPECT_TRUE(frames[1].rgb.empty());
  EXPECT_TRUE(frames[1].mask.empty());
  EXPECT_NEAR(frames[1].depth[1], 1.0f, 1e-4f);
  read.cameraFrames(0, frames);
  EXPECT_NEAR(frames[1].depth[0], 0.2f, 2e-5f);
}

TEST(ReplayCamera, CorruptCameraSectionIsAnInputError) {
  // A camera wider than any real one.
  std::vector<ReplayCameraTrack> tracks = episodeWithCameras().cameras;
  tracks[0].width = 100000;
  tracks[0].depth.assign(tracks[0].pixels() * 2, 0);
  tracks[0].rgb.assign(tracks[0].pixels() * 6, 0);
  tracks[0].mask.assign(tracks[0].pixels() * 2, 0);
  BinaryWriter bad;
  writeCameraTracks(bad, tracks, 2);
  BinaryReader in(bad.bytes(), "bad.dreplay");
  EXPECT_THROW(readCameraTracks(in, 2), InputError);
  // Arrays shorter than the episode: refused by the reader.
  BinaryWriter shortArrays;
  writeCameraTracks(shortArrays, episodeWithCameras().cameras, 1);
  BinaryReader shortIn(shortArrays.bytes(), "short.dreplay");
  EXPECT_THROW(readCameraTracks(shortIn, 2), InputError);
}

TEST(ReplayCamera, VersionOneFileStillLoads) {
  // Written by the build before camera frames (tests/testdata/replay/README.md).
  const ReplayEpisode old = readReplayFile(std::filesystem::path(DOJO_TESTDATA_DIR) / "replay" / "cartpole_v1.dreplay");
  EXPECT_EQ(old.header.sceneId, "cartpole");
  EXPECT_EQ(old.steps(), 20);
  EXPECT_DOUBLE_EQ(old.header.recordedReturn, 20.0);
  EXPECT_EQ(old.bodies(), 3);
  EXPECT_TRUE(old.cameras.empty());
  // Written again it becomes version 2 and reads back the same.
  const ReplayEpisode again = decodeReplay(encodeReplay(old), "again.dreplay");
  EXPECT_EQ(again.steps(), 20);
  EXPECT_TRUE(again.poses.isApprox(old.poses));
}

// Trains PPO briefly on camera_counting (5-step episodes) keeping every 2nd episode; returns the run folder.
std::filesystem::path recordRun(const ScratchDir& dir, const std::string& extra) {
  const std::string yaml =
      "scene:\n  id: camera_counting\n  params: {episode_length: 5}\n"
      "algorithm:\n  id: ppo\n  params: {n_steps: 16, batch_size: 16, n_epochs: 1}\n"
      "trainer:\n  seed: 2\n  steps: 40\n  n_envs: 1\n  eval_every: 0\n  checkpoint_every: 0\n  log_every: 0\n"
      "  record_every_n: 2\n" +
      extra;
  const RunConfig config = testing::configFromText(testSceneCatalog(), yaml);
  Session session(testSceneCatalog(), config, dir / "run");
  session.start();
  session.wait();
  EXPECT_EQ(session.state().status, RunStatus::Finished) << session.state().error;
  return dir / "run";
}

TEST(ReplayCamera, SessionRecordsWhatTheCameraSawAtEveryStep) {
  ScratchDir dir;
  const auto run = recordRun(dir, "");
  int files = 0;
  std::vector<CameraFrame> frames;
  for (const auto& entry : std::filesystem::directory_iterator(run / "replays")) {
    if (entry.path().extension() != ".dreplay") continue;
    ++files;
    const ReplayEpisode e = readReplayFile(entry.path());
    ASSERT_EQ(e.steps(), 5);
    ASSERT_EQ(e.cameras.size(), 1u) << entry.path();
    // Step t's frame is what the camera saw when action t was chosen: after t steps.
    for (int t = 0; t < e.steps(); ++t) {
      e.cameraFrames(t, frames);
      ASSERT_EQ(frames.size(), 1u);
      const CameraFrame& f = frames[0];
      ASSERT_EQ(f.width * f.height, CameraCountingEnv::kWidth * CameraCountingEnv::kHeight);
      for (int i = 0; i < f.width * f.height; ++i) {
        const auto p = static_cast<std::size_t>(i);
        EXPECT_NEAR(f.depth[p], CameraCountingEnv::cameraDepth(i, t), 1e-4f) << "t " << t << " pixel " << i;
        EXPECT_EQ(f.rgb[3 * p + 1], CameraCountingEnv::cameraRgb(i, 1, t));
        EXPECT_EQ(f.mask[p], CameraCountingEnv::cameraMask(i, t));
      }
    }
  }
  EXPECT_GE(files, 2);
}

TEST(ReplayCamera, RecordCamerasOffStoresNone) {
  ScratchDir dir;
  const auto run = recordRun(dir, "  record_cameras: false\n");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(run / "replays"))
    if (entry.path().extension() == ".dreplay") {
      ++files;
      EXPECT_TRUE(readReplayFile(entry.path()).cameras.empty());
    }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace dojo::core
