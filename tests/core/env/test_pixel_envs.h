#pragma once
// A tiny scripted pixel env for testing the pixel wrappers against hand-made frames.

#include <functional>
#include <vector>

#include "core/base/binary_io.h"
#include "core/env/pixel_env.h"

namespace dojo::core::testing {

/// Frame k (k = frames since reset, 0 at reset) is `draw(k)`; a frame's reward is `reward(k)` (term
/// `value`, weight 1) and the episode terminates on frame `episodeLength`. Records every action it got.
/// Actions are Discrete(4). The snapshot holds the frame counter.
class ScriptedPixelEnv final : public PixelEnv {
 public:
  using Draw = std::function<void(int frame, std::vector<std::uint8_t>& pixels)>;

  ScriptedPixelEnv(
      FrameShape shape, Draw draw, int episodeLength = 1000,
      std::function<double(int)> reward = [](int) { return 0.0; })
      : PixelEnv(shape), m_draw(std::move(draw)), m_reward(std::move(reward)), m_episodeLength(episodeLength) {
    m_actionSpace = Space::discrete(4);
    m_terms = {{.key = "value", .label = "Value", .help = "The scripted reward.", .defaultWeight = 1.0}};
    m_rewardWeights = Eigen::VectorXd::Ones(1);
    m_pixels.resize(shape.size());
  }

  const Space& actionSpace() const override { return m_actionSpace; }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_terms; }

  void resetFrame(std::optional<std::uint64_t>) override {
    m_frame = 0;
    ++m_resets;
  }
  void stepFrame(const Eigen::VectorXf& action, StepResult& out) override {
    ++m_frame;
    actions.push_back(static_cast<int>(action[0]));
    out.rewardTerms.resize(1);
    out.rewardTerms[0] = m_reward(m_frame);
    out.reward = weightedReward(out.rewardTerms);
    out.terminated = m_frame >= m_episodeLength;
    out.truncated = false;
    out.success = false;
  }
  const std::uint8_t* frame() override {
    m_draw(m_frame, m_pixels);
    return m_pixels.data();
  }

  std::string snapshot() const override {
    BinaryWriter out;
    out.write<std::int32_t>(m_frame);
    return out.bytes();
  }
  void restore(const std::string& snapshot) override {
    BinaryReader in(snapshot, "scripted snapshot");
    const auto frame = in.read<std::int32_t>();
    if (!in.atEnd()) in.corrupt("trailing bytes");
    m_frame = frame;
  }

  /// Frames since the last reset, and resets so far.
  int framesSinceReset() const { return m_frame; }
  int resets() const { return m_resets; }
  /// Every action received, in order.
  std::vector<int> actions;

 private:
  Draw m_draw;
  std::function<double(int)> m_reward;
  int m_episodeLength;
  int m_frame = 0, m_resets = 0;
  std::vector<std::uint8_t> m_pixels;
  Space m_actionSpace;
  std::vector<RewardTermSpec> m_terms;
};

/// A one-channel frame whose every pixel is the frame number (mod 256).
inline ScriptedPixelEnv::Draw uniformFrames() {
  return [](int frame, std::vector<std::uint8_t>& pixels) {
    std::fill(pixels.begin(), pixels.end(), static_cast<std::uint8_t>(frame));
  };
}

}  // namespace dojo::core::testing
