#pragma once
// `observation: encoder`: the image part of a scene's observation replaced by a frozen encoder's
// features (gripper-spec §2: the 100-d latent, plus the width channel for the full task → 101).

#include <memory>
#include <string>
#include <vector>

#include "core/env/env_wrapper.h"
#include "core/env/observation_encoder.h"

namespace dojo::core {

/// The observation becomes [encoder(image), extras...]. Which values are the image and which are
/// extras depends on the wrapped observation:
/// - an image Box {C, H, W} whose one plane holds encoder->inputSize() values: the image is channel 0,
///   and every further channel c contributes its first value [c, 0, 0] (the spec's width channel);
/// - any other Box with at least inputSize() values: the first inputSize() values are the image, the
///   rest are appended unchanged.
/// Latent bounds are ±infinity; extras keep theirs. Stepping allocates nothing.
class EncodedObservationEnv final : public EnvWrapper {
 public:
  /// Wraps `inner` (Box observations) with `encoder`; `where` names the encoder file in errors. A
  /// scene observation that cannot feed the encoder throws InputError at {where, "encoder_file"}.
  EncodedObservationEnv(std::unique_ptr<Env> inner, std::unique_ptr<ObservationEncoder> encoder,
                        const std::string& where);

  /// The observation an encoder of `imageSize` values → `features` makes of `space`; the flat indices
  /// of the extras go to `extras` when given. Throws InputError at {where, "encoder_file"} when the
  /// space cannot feed the encoder.
  static Space encodedSpace(const Space& space, Eigen::Index imageSize, Eigen::Index features, const std::string& where,
                            std::vector<Eigen::Index>* extras = nullptr);

  const Space& observationSpace() const override { return m_observationSpace; }
  void reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) override;
  void step(const Eigen::VectorXf& action, StepResult& out) override;
  /// The wrapper keeps no state of its own: the wrapped env's snapshot.
  std::string snapshot() const override { return m_inner->snapshot(); }
  void restore(const std::string& snapshot) override { m_inner->restore(snapshot); }

 private:
  void encode(const Eigen::VectorXf& raw, Eigen::VectorXf& out);

  std::unique_ptr<ObservationEncoder> m_encoder;
  Space m_observationSpace;
  // Flat indices of the extras in the wrapped observation, in output order.
  std::vector<Eigen::Index> m_extras;
  Eigen::VectorXf m_raw;
  Eigen::VectorXf m_features;
  StepResult m_innerResult;
};

}  // namespace dojo::core
