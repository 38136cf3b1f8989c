#pragma once
// "camera_counting": a tiny test scene with one 8×6 camera, so core/train and the studio's tests
// can check camera frames (the camera dock, replays) without linking scenes/ or a rasterizer.

#include <algorithm>
#include <limits>
#include <memory>

#include "core/base/binary_io.h"
#include "core/env/env.h"
#include "core/env/scene_registry.h"

namespace dojo::core::testing {

/// Episodes of `episode_length` steps with observation [count] and reward = action. Two bodies
/// (a box and a sphere). Its camera "front" (8×6, near 0.1 m, far 4 m) shows, after `count` steps,
/// cameraDepth(i, count), cameraRgb(i, count) and cameraMask(i, count) at pixel i (row-major).
class CameraCountingEnv final : public Env {
 public:
  static constexpr int kWidth = 8;
  static constexpr int kHeight = 6;
  static constexpr float kNear = 0.1f;
  static constexpr float kFar = 4.0f;

  /// The picture: depth rises left to right and with every step; pixels past far see nothing.
  static float cameraDepth(int i, int count) { return std::min(kFar, 0.5f + 0.05f * i + 0.25f * count); }
  static std::uint8_t cameraRgb(int i, int channel, int count) {
    return static_cast<std::uint8_t>((i * 5 + channel * 80 + count * 11) % 256);
  }
  static std::int32_t cameraMask(int i, int count) {
    return cameraDepth(i, count) >= kFar ? -1 : (i / kWidth + count) % 2;
  }

  explicit CameraCountingEnv(int episodeLength) : m_length(episodeLength) {
    const float inf = std::numeric_limits<float>::infinity();
    m_observationSpace = Space::box(Eigen::VectorXf::Constant(1, -inf), Eigen::VectorXf::Constant(1, inf));
    m_actionSpace = Space::box(Eigen::VectorXf::Constant(1, -1.0f), Eigen::VectorXf::Constant(1, 1.0f));
    m_terms = {{.key = "action", .label = "Action", .help = "The action.", .defaultWeight = 1.0}};
    m_rewardWeights = Eigen::VectorXd::Ones(1);
    render();
  }
  static std::vector<ParamSpec> specs() {
    ParamSpec length{.key = "episode_length", .min = 1, .max = 1000, .when = ApplyWhen::Restart};
    length.type = ParamType::Int;
    length.defaultValue = 5LL;
    return {length};
  }

  const Space& observationSpace() const override { return m_observationSpace; }
  const Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_terms; }
  void reset(std::optional<std::uint64_t>, Eigen::VectorXf& observation) override {
    m_count = 0;
    render();
    observation = Eigen::VectorXf::Zero(1);
  }
  void step(const Eigen::VectorXf& action, StepResult& out) override {
    ++m_count;
    render();
    out.rewardTerms = Eigen::VectorXd::Constant(1, action[0]);
    out.reward = weightedReward(out.rewardTerms);
    out.terminated = m_count >= m_length;
    out.truncated = false;
    out.observation = Eigen::VectorXf::Constant(1, static_cast<float>(m_count));
  }
  void setParams(const ParamSet&) override {}
  std::string snapshot() const override {
    BinaryWriter out;
    out.write<int>(m_count);
    return out.bytes();
  }
  void restore(const std::string& snapshot) override {
    BinaryReader in(snapshot, "camera_counting");
    m_count = in.read<int>();
    render();
  }
  RenderDescription renderDescription() const override {
    RenderDescription d;
    d.bodies.push_back({.name = "box", .shape = BodyVisual::Shape::Box, .size = {0.2f, 0.2f, 0.2f}});
    d.bodies.push_back({.name = "ball", .shape = BodyVisual::Shape::Sphere, .size = {0.1f, 0.1f, 0.1f}});
    return d;
  }
  void poses(PoseSnapshot& out) const override {
    out.poses.resize(2);
    out.poses[0].position = {0.0f, 0.0f, 0.1f * static_cast<float>(m_count)};
    out.poses[1].position = {0.3f, 0.0f, 0.1f};
  }
  void cameraFrames(std::vector<CameraFrame>& out) const override {
    out.resize(1);
    out[0] = m_frame;
  }

 private:
  // The frame the camera sees after m_count steps.
  void render() {
    m_frame.name = "front";
    m_frame.width = kWidth;
    m_frame.height = kHeight;
    m_frame.nearPlane = kNear;
    m_frame.farPlane = kFar;
    m_frame.depth.resize(kWidth * kHeight);
    m_frame.rgb.resize(3 * kWidth * kHeight);
    m_frame.mask.resize(kWidth * kHeight);
    for (int i = 0; i < kWidth * kHeight; ++i) {
      m_frame.depth[static_cast<std::size_t>(i)] = cameraDepth(i, m_count);
      for (int c = 0; c < 3; ++c) m_frame.rgb[static_cast<std::size_t>(3 * i + c)] = cameraRgb(i, c, m_count);
      m_frame.mask[static_cast<std::size_t>(i)] = cameraMask(i, m_count);
    }
  }

  int m_length;
  int m_count = 0;
  CameraFrame m_frame;
  Space m_observationSpace, m_actionSpace;
  std::vector<RewardTermSpec> m_terms;
};

/// Registers "camera_counting", default algorithm PPO.
inline void registerCameraCountingScene(SceneRegistry& registry) {
  registry.add({.id = "camera_counting",
                .displayName = "Camera counting (test)",
                .description = "A tiny test env with one small camera whose images change every step.",
                .paramSpecs = [] { return CameraCountingEnv::specs(); },
                .create = [](const ParamSet& params) -> std::unique_ptr<Env> {
                  return std::make_unique<CameraCountingEnv>(static_cast<int>(params.number("episode_length")));
                },
                .createBatch = {},
                .defaultAlgorithm = "ppo"});
}

}  // namespace dojo::core::testing
