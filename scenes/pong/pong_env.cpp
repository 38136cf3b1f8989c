// Pong-like, ALE-free (gym study spec §2): the rules are PongGame's (pong_game.cpp), the frame
// PongRenderer's. This file makes them a pixel scene.
//
// 1. One step is one 60 Hz frame; the frame skip, max-pool, grey, 84 × 84 resize, frame stack, no-op reset
//    and reward clipping are the env pipeline's PixelPreprocessing wrappers (core/env), configured by this
//    scene's `Preprocessing` keys, DeepMind's by default.
// 2. Reward = w₁·player_point + w₂·cpu_point with (w₁, w₂) = (+1, −1): ALE's Δ(player − CPU) score.
// 3. Terminated when a side reaches points_to_win; success when that side is the player.
// 4. The frame is drawn only when asked for, so skipped frames cost only the game's arithmetic.
#include "scenes/pong/pong_env.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/base/binary_io.h"
#include "core/env/rng_state_io.h"

namespace dojo::scenes {
namespace {
using G = PongGeometry;
constexpr std::uint32_t kSnapshotVersion = 1;
// Drawing scale, metres per pixel, and depths of the boxes towards the camera.
constexpr float kMetresPerPixel = 0.01f;
constexpr float kBoardDepth = 0.01f, kPieceDepth = 0.03f;

Eigen::Vector4f colorOf(const std::array<std::uint8_t, 3>& rgb) {
  return {static_cast<float>(rgb[0]) / 255.0f, static_cast<float>(rgb[1]) / 255.0f, static_cast<float>(rgb[2]) / 255.0f,
          1.0f};
}
// The centre of the pixel rectangle [x, x + w) × [y, y + h) on the upright board (z up, frame top at z = 2.1 m).
Eigen::Vector3f boardPoint(float x, float y, float w, float h, float depth) {
  return {(x + 0.5f * w - 0.5f * G::kWidth) * kMetresPerPixel, depth,
          (static_cast<float>(G::kHeight) - (y + 0.5f * h)) * kMetresPerPixel};
}
}  // namespace

PongEnv::PongEnv(const PongConfig& config)
    : core::PixelEnv({G::kHeight, G::kWidth, 3}), m_game(config.rules), m_frame(PongRenderer::kFrameBytes) {
  m_actionSpace = core::Space::discrete(6);
  m_rewardTerms = {{.key = "player_point",
                    .label = "Player point",
                    .help = "1 on the frame the agent scores a point (per episode: the agent's score).",
                    .defaultWeight = 1.0},
                   {.key = "cpu_point",
                    .label = "CPU point",
                    .help = "1 on the frame the CPU scores a point (per episode: the CPU's score).",
                    .defaultWeight = -1.0}};
  m_rewardWeights.resize(2);
  m_rewardWeights << 1.0, -1.0;
}

void PongEnv::setParams(const core::ParamSet& params) { m_game.setRules(core::configFrom<PongConfig>(params).rules); }

void PongEnv::resetFrame(std::optional<std::uint64_t> seed) {
  if (seed) m_rng.reseed(*seed);
  m_game.reset(m_rng);
  m_frameStale = true;
}

void PongEnv::stepFrame(const Eigen::VectorXf& action, core::StepResult& out) {
  const int index = std::clamp(static_cast<int>(std::lround(action[0])), 0, 5);
  const PongFrameEvents events = m_game.step(static_cast<PongAction>(index), m_rng);
  m_frameStale = true;
  out.rewardTerms.resize(2);
  out.rewardTerms[0] = events.playerPoint ? 1.0 : 0.0;
  out.rewardTerms[1] = events.cpuPoint ? 1.0 : 0.0;
  out.reward = weightedReward(out.rewardTerms);
  out.terminated = events.gameOver;
  out.truncated = false;
  out.success = events.gameOver && m_game.state().playerScore >= m_game.rules().pointsToWin;
}

const std::uint8_t* PongEnv::frame() {
  if (m_frameStale) {
    m_renderer.render(m_game.state(), m_frame.data());
    m_frameStale = false;
  }
  return m_frame.data();
}

std::string PongEnv::snapshot() const {
  const PongState& s = m_game.state();
  core::BinaryWriter out;
  out.write<std::uint32_t>(kSnapshotVersion);
  out.write<double>(s.playerY);
  out.write<double>(s.playerSpeed);
  for (int value :
       {s.cpuY, s.ballX, s.ballY, s.ballVx, s.ballVy, s.serveTimer, s.serveDirection, s.playerScore, s.cpuScore})
    out.write<std::int32_t>(value);
  out.write<std::uint8_t>(s.ballInPlay ? 1 : 0);
  out.write<std::int64_t>(s.frame);
  core::writeRngState(out, m_rng);
  return out.bytes();
}

void PongEnv::restore(const std::string& snapshot) {
  core::BinaryReader in(snapshot, "pong snapshot");
  if (in.read<std::uint32_t>() != kSnapshotVersion) in.corrupt("pong snapshot version");
  PongState s;
  s.playerY = in.read<double>();
  s.playerSpeed = in.read<double>();
  for (int* value : {&s.cpuY, &s.ballX, &s.ballY, &s.ballVx, &s.ballVy, &s.serveTimer, &s.serveDirection,
                     &s.playerScore, &s.cpuScore})
    *value = in.read<std::int32_t>();
  const auto inPlay = in.read<std::uint8_t>();
  s.frame = in.read<std::int64_t>();
  core::Rng rng;
  core::readRngState(in, rng);
  if (!in.atEnd()) in.corrupt("trailing bytes");
  // Values the game cannot reach are refused, so a restored frame can always be drawn.
  if (inPlay > 1 || !std::isfinite(s.playerY) || !std::isfinite(s.playerSpeed) || s.playerY < G::kPaddleMinY ||
      s.playerY > G::kPaddleMaxY || s.cpuY < G::kPaddleMinY || s.cpuY > G::kPaddleMaxY || s.playerScore < 0 ||
      s.cpuScore < 0 || s.serveTimer < 0 || s.frame < 0)
    in.corrupt("pong state");
  s.ballInPlay = inPlay == 1;
  m_game.setState(s);
  m_rng = rng;
  m_frameStale = true;
}

core::RenderDescription PongEnv::renderDescription() const {
  using Shape = core::BodyVisual::Shape;
  const float s = kMetresPerPixel;
  core::RenderDescription d;
  auto box = [&](const char* name, float w, float depth, float h, const std::array<std::uint8_t, 3>& rgb) {
    d.bodies.push_back(
        {.name = name, .shape = Shape::Box, .size = Eigen::Vector3f(w * s, depth, h * s), .color = colorOf(rgb)});
  };
  box("court", G::kWidth, kBoardDepth, G::kHeight, PongColors::kBackground);
  box("top_wall", G::kWidth, kPieceDepth, G::kCourtTop - G::kTopWallFirst, PongColors::kWall);
  box("bottom_wall", G::kWidth, kPieceDepth, G::kHeight - G::kCourtBottom, PongColors::kWall);
  box("cpu_paddle", G::kPaddleWidth, kPieceDepth, G::kPaddleHeight, PongColors::kCpu);
  box("player_paddle", G::kPaddleWidth, kPieceDepth, G::kPaddleHeight, PongColors::kPlayer);
  box("ball", G::kBallWidth, kPieceDepth, G::kBallHeight, PongColors::kBall);
  d.cameraTarget = Eigen::Vector3f(0.0f, 0.0f, 0.5f * G::kHeight * s);
  d.cameraDistance = 3.2f;
  return d;
}

void PongEnv::poses(core::PoseSnapshot& out) const {
  // The board sits behind the pieces (+y is away from the default camera); a ball out of play hides behind it.
  const PongState& st = m_game.state();
  const float front = -0.5f * (kBoardDepth + kPieceDepth);
  const auto height = static_cast<float>(G::kHeight);
  out.poses.resize(6);
  out.poses[0].position = boardPoint(0, 0, G::kWidth, height, 0.0f);
  out.poses[1].position = boardPoint(0, G::kTopWallFirst, G::kWidth, G::kCourtTop - G::kTopWallFirst, front);
  out.poses[2].position = boardPoint(0, G::kCourtBottom, G::kWidth, height - G::kCourtBottom, front);
  out.poses[3].position = boardPoint(G::kCpuX, static_cast<float>(st.cpuY), G::kPaddleWidth, G::kPaddleHeight, front);
  out.poses[4].position =
      boardPoint(G::kPlayerX, static_cast<float>(st.playerY), G::kPaddleWidth, G::kPaddleHeight, front);
  out.poses[5].position = st.ballInPlay ? boardPoint(static_cast<float>(st.ballX), static_cast<float>(st.ballY),
                                                     G::kBallWidth, G::kBallHeight, front)
                                        : boardPoint(G::kServeX, G::kServeY, G::kBallWidth, G::kBallHeight, 0.1f);
  for (auto& pose : out.poses) pose.orientation = Eigen::Quaternionf::Identity();
}

void registerPong(core::SceneRegistry& registry) {
  registry.add({.id = "pong",
                .displayName = "Pong",
                .description =
                    "Pong-like, ALE-free: return the ball past a CPU paddle, first to 21; 210x160 RGB "
                    "frames with DeepMind's preprocessing (no-op reset, frame skip 4 with max-pool, grey "
                    "84x84, stack 4, reward sign) by default. Not ALE's Pong; its scores are not ALE scores.",
                .paramSpecs = [] { return core::paramSpecsOf<PongConfig>(); },
                .create = [](const core::ParamSet& params) -> std::unique_ptr<core::Env> {
                  return std::make_unique<PongEnv>(core::configFrom<PongConfig>(params));
                },
                .createBatch = {},
                .defaultAlgorithm = "random",
                .resetDependsOnSeed = false});
}

}  // namespace dojo::scenes
