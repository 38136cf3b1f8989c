#pragma once
// `observation: encoder` in a run: the autoencoder file's encoder as a core::ObservationEncoder and
// the scene entry whose copies observe through it.

#include <memory>
#include <utility>
#include <vector>

#include "core/env/env_factory.h"
#include "core/env/observation_encoder.h"
#include "core/env/scene_registry.h"
#include "core/env/space.h"
#include "core/train/autoencoder_file.h"
#include "core/train/observation_settings.h"

namespace dojo::core {

/// An autoencoder's encoder network, frozen: image · inputScale → encoder → features.
class NetworkObservationEncoder final : public ObservationEncoder {
 public:
  /// Takes the model's encoder and input scale.
  explicit NetworkObservationEncoder(const AutoencoderModel& model);
  int inputSize() const override { return m_network.inputSize(); }
  int outputSize() const override { return m_network.outputSize(); }
  void encode(const Eigen::Ref<const Eigen::VectorXf>& image, Eigen::VectorXf& features) override;
  std::unique_ptr<ObservationEncoder> clone() const override;

 private:
  NetworkObservationEncoder(const nn::Network& network, float scale) : m_network(network), m_scale(scale) {}
  nn::Network m_network;
  float m_scale;
  nn::Matrix m_input;
};

/// The encoder of `settings` (nullptr when observation is "scene"). An empty or bad encoder_file
/// throws InputError naming the file and its field (or trainer.encoder_file when empty).
std::unique_ptr<ObservationEncoder> loadObservationEncoder(const ObservationSettings& settings);

/// The env pipeline's copy wrapper for `settings` (makeAgentBatchEnv's wrapCopy): empty when
/// observation is "scene"; else one that wraps every (preprocessed) scene copy in an
/// EncodedObservationEnv over a clone of the file's encoder, loaded once here.
EnvCopyWrapper observationWrapper(const ObservationSettings& settings);

/// The observation spaces a learner sees under `settings`: `spaces` (observation, action per
/// behaviour) with every observation replaced by the encoded one. Checks the encoder file and that
/// it fits each observation (InputError otherwise), so bad input stops a run before it starts.
std::vector<std::pair<Space, Space>> observedSpaces(const ObservationSettings& settings, const SceneEntry& scene,
                                                    std::vector<std::pair<Space, Space>> spaces);

}  // namespace dojo::core
