#pragma once
// PixelEnv: a single-agent env whose observation is an 8-bit image, so the pixel wrappers can work on bytes.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "core/env/env.h"

namespace dojo::core {

/// The size of an 8-bit frame stored row by row, each pixel's channels together (height × width × channels).
struct FrameShape {
  /// Rows, ≥ 1.
  int height = 0;
  /// Columns, ≥ 1.
  int width = 0;
  /// Channels per pixel: 3 for RGB, 1 for grey.
  int channels = 0;

  /// Bytes of one frame.
  std::size_t size() const {
    return static_cast<std::size_t>(height) * static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  }
  bool operator==(const FrameShape&) const = default;
};

/// An env that renders its observation as an 8-bit frame. Scenes implement resetFrame(), stepFrame() and
/// frame(); reset() and step() then turn the frame into the float observation: a Box [0, 255] of shape
/// {channels, height, width} (planes, as core::Space images are). Wrappers of core/env (frame skip,
/// grayscale, resize, no-op reset, sticky actions) are PixelEnvs over a PixelEnv, so frames nobody
/// observes are never converted to floats.
class PixelEnv : public Env {
 public:
  /// An env producing frames of `shape` (every dimension ≥ 1).
  explicit PixelEnv(FrameShape shape);

  /// The size of frame().
  const FrameShape& frameShape() const { return m_frameShape; }
  /// Box [0, 255] with shape {channels, height, width}.
  const Space& observationSpace() const final { return m_observationSpace; }

  /// Starts an episode as Env::reset does, without writing an observation.
  virtual void resetFrame(std::optional<std::uint64_t> seed) = 0;
  /// Advances one frame as Env::step does, filling everything of `out` but the observation (left untouched).
  virtual void stepFrame(const Eigen::VectorXf& action, StepResult& out) = 0;
  /// The current frame, frameShape().size() bytes; valid until the env is next reset, stepped or restored.
  virtual const std::uint8_t* frame() = 0;

  /// resetFrame(), then the frame as the observation.
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) final;
  /// stepFrame(), then the frame as the observation.
  void step(const Eigen::VectorXf& action, StepResult& out) final;

 private:
  FrameShape m_frameShape;
  Space m_observationSpace;
};

/// The frame shape of `inner`; throws std::invalid_argument when it is null (for wrapper constructors).
FrameShape frameShapeOf(const std::unique_ptr<PixelEnv>& inner);

/// Writes a frame (height × width × channels bytes) into `observation` as floats in channel-plane order.
void frameToObservation(const std::uint8_t* frame, const FrameShape& shape, Eigen::VectorXf& observation);

/// Base of the wrappers that turn one PixelEnv into another: forwards the action space, reward terms,
/// success, parameters and drawing to the wrapped env and hands it the wrapper's reward weights.
class PixelWrapper : public PixelEnv {
 public:
  /// Wraps `inner` (not null); the wrapper's own frames have `shape`. Taken by rvalue reference so a
  /// derived wrapper may compute `shape` from `inner` in the same call.
  PixelWrapper(std::unique_ptr<PixelEnv>&& inner, FrameShape shape);

  const Space& actionSpace() const override { return m_inner->actionSpace(); }
  const std::vector<RewardTermSpec>& rewardTerms() const override { return m_inner->rewardTerms(); }
  bool definesSuccess() const override { return m_inner->definesSuccess(); }
  void setParams(const ParamSet& params) override { m_inner->setParams(params); }
  RenderDescription renderDescription() const override { return m_inner->renderDescription(); }
  void poses(PoseSnapshot& out) const override { m_inner->poses(out); }
  void cameraFrames(std::vector<CameraFrame>& out) const override { m_inner->cameraFrames(out); }
  bool applyPush(const ExternalPush& push) override { return m_inner->applyPush(push); }

  /// The wrapped env.
  PixelEnv& inner() { return *m_inner; }

 protected:
  /// Hands the wrapper's reward weights to the wrapped env (call before stepping it).
  void passWeights() { m_inner->setRewardWeights(m_rewardWeights); }

  std::unique_ptr<PixelEnv> m_inner;
};

}  // namespace dojo::core
