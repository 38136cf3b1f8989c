// The frozen encoder of a run: loaded once from the autoencoder file, cloned into every env copy
// (each copy owns its network buffers), and applied by EncodedObservationEnv around the scene.
#include "core/train/encoder_observation.h"

#include "core/base/input_error.h"
#include "core/env/encoded_observation_env.h"

namespace dojo::core {

NetworkObservationEncoder::NetworkObservationEncoder(const AutoencoderModel& model)
    : m_network(model.encoder), m_scale(model.inputScale) {}

void NetworkObservationEncoder::encode(const Eigen::Ref<const Eigen::VectorXf>& image, Eigen::VectorXf& features) {
  // The raw observation scaled as the training images were, then one forward pass.
  m_input.resize(image.size(), 1);
  m_input.col(0) = image * m_scale;
  features = m_network.forward(m_input, false).col(0);
}

std::unique_ptr<ObservationEncoder> NetworkObservationEncoder::clone() const {
  return std::unique_ptr<ObservationEncoder>(new NetworkObservationEncoder(m_network, m_scale));
}

std::unique_ptr<ObservationEncoder> loadObservationEncoder(const ObservationSettings& settings) {
  if (settings.observation != "encoder") return nullptr;
  if (settings.encoderFile.empty())
    throw InputError({.key = "trainer.encoder_file"}, "observation: encoder needs an encoder_file");
  return std::make_unique<NetworkObservationEncoder>(readAutoencoderFile(settings.encoderFile));
}

EnvCopyWrapper observationWrapper(const ObservationSettings& settings) {
  std::shared_ptr<const ObservationEncoder> encoder = loadObservationEncoder(settings);
  if (!encoder) return {};
  const std::string where = settings.encoderFile;
  return [encoder, where](std::unique_ptr<Env> env) -> std::unique_ptr<Env> {
    return std::make_unique<EncodedObservationEnv>(std::move(env), encoder->clone(), where);
  };
}

std::vector<std::pair<Space, Space>> observedSpaces(const ObservationSettings& settings, const SceneEntry& scene,
                                                    std::vector<std::pair<Space, Space>> spaces) {
  const auto encoder = loadObservationEncoder(settings);
  if (!encoder) return spaces;
  if (!scene.create)
    throw InputError(
        {.key = "trainer.observation"},
        "scene '" + scene.id + "' builds its own batch env; observation: encoder needs a scene run as copies");
  for (auto& [observation, action] : spaces)
    observation = EncodedObservationEnv::encodedSpace(observation, encoder->inputSize(), encoder->outputSize(),
                                                      settings.encoderFile);
  return spaces;
}

}  // namespace dojo::core
