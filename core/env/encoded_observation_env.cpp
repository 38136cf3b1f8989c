// The frozen-encoder observation: the image slice goes through the encoder, the extras (the
// gripper width) are copied after the features; everything else of the step passes through.
#include "core/env/encoded_observation_env.h"

#include <limits>

#include "core/base/input_error.h"

namespace dojo::core {

Space EncodedObservationEnv::encodedSpace(const Space& space, Eigen::Index image, Eigen::Index features,
                                          const std::string& where, std::vector<Eigen::Index>* extrasOut) {
  const InputLocation at{where, 0, 0, "encoder_file"};
  if (space.kind != Space::Kind::Box) throw InputError(at, "observation: encoder needs a Box observation");
  const Eigen::Index total = space.flatSize();

  // Which wrapped values are extras: the first value of every further image channel, or the tail.
  std::vector<Eigen::Index> extras;
  if (space.shape.size() == 3 && static_cast<Eigen::Index>(space.shape[1]) * space.shape[2] == image) {
    for (int c = 1; c < space.shape[0]; ++c) extras.push_back(static_cast<Eigen::Index>(c) * image);
  } else if (total >= image) {
    for (Eigen::Index i = image; i < total; ++i) extras.push_back(i);
  } else {
    throw InputError(at, "the encoder takes images of " + std::to_string(image) +
                             " values, the scene's observation has only " + std::to_string(total));
  }

  // Features are unbounded; extras keep the wrapped bounds.
  const Eigen::Index size = features + static_cast<Eigen::Index>(extras.size());
  const float inf = std::numeric_limits<float>::infinity();
  Eigen::VectorXf low = Eigen::VectorXf::Constant(size, -inf), high = Eigen::VectorXf::Constant(size, inf);
  for (std::size_t k = 0; k < extras.size(); ++k) {
    low[features + static_cast<Eigen::Index>(k)] = space.low[extras[k]];
    high[features + static_cast<Eigen::Index>(k)] = space.high[extras[k]];
  }
  if (extrasOut) *extrasOut = std::move(extras);
  return Space::box(low, high);
}

EncodedObservationEnv::EncodedObservationEnv(std::unique_ptr<Env> inner, std::unique_ptr<ObservationEncoder> encoder,
                                             const std::string& where)
    : EnvWrapper(std::move(inner)), m_encoder(std::move(encoder)) {
  if (!m_encoder) throw std::invalid_argument("EncodedObservationEnv needs an encoder");
  m_observationSpace =
      encodedSpace(m_inner->observationSpace(), m_encoder->inputSize(), m_encoder->outputSize(), where, &m_extras);
  m_features.resize(m_encoder->outputSize());
}

void EncodedObservationEnv::encode(const Eigen::VectorXf& raw, Eigen::VectorXf& out) {
  const Eigen::Index features = m_encoder->outputSize();
  m_encoder->encode(raw.head(m_encoder->inputSize()), m_features);
  out.resize(m_observationSpace.flatSize());
  out.head(features) = m_features;
  for (std::size_t k = 0; k < m_extras.size(); ++k) out[features + static_cast<Eigen::Index>(k)] = raw[m_extras[k]];
}

void EncodedObservationEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  passWeights();
  m_inner->reset(seed, m_raw);
  encode(m_raw, observation);
}

void EncodedObservationEnv::step(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  m_inner->step(action, m_innerResult);
  encode(m_innerResult.observation, out.observation);
  out.reward = m_innerResult.reward;
  out.terminated = m_innerResult.terminated;
  out.truncated = m_innerResult.truncated;
  out.rewardTerms = m_innerResult.rewardTerms;
  out.success = m_innerResult.success;
}

}  // namespace dojo::core
