// DQN's plain or dueling Q-function; the dueling streams follow stable-baselines' deepq
// FeedForwardPolicy (dueling=True): "action_value" and "state_value" MLPs of the same layer widths
// over the extracted features, q = state_score + action_scores − mean(action_scores).
#include "core/rl/dqn/dqn_q_function.h"

#include "core/rl/dqn/dqn_algorithm.h"

namespace dojo::rl {
namespace {

nn::MlpSpec qNetworkSpec(const DqnConfig& config, int inputs, int actions) {
  nn::MlpSpec spec;
  spec.inputSize = inputs;
  spec.hidden = config.netArch;
  spec.outputSize = actions;
  spec.activation = config.activationFn;
  spec.normalization = config.normalization;
  spec.init = nn::Init::TorchDefault;
  return spec;
}

}  // namespace

DqnQFunction::DqnQFunction(const DqnConfig& config, const core::Space& observation, int actions, core::Rng& rng)
    : m_dueling(config.dueling) {
  if (m_dueling) {
    // Both streams read the extractor's features: no shared layers, the trunk's gradient unscaled.
    BranchingQSpec spec;
    spec.sharedArch = {};
    spec.branchArch = config.netArch;
    spec.valueArch = config.netArch;
    spec.branchSizes = {actions};
    spec.activation = config.activationFn;
    spec.normalization = config.normalization;
    spec.trunkGradientScale = 1.0f;
    m_streams = BranchingQNetwork(config.features, observation, spec, rng);
    m_grad.resize(1);
    return;
  }
  // The CNN trunk (when the extractor has one), then the MLP to one value per action.
  nn::Network trunk = makeTrunk(config.features, observation, rng);
  nn::Network head(qNetworkSpec(config, featureSize(trunk, observation), actions), rng);
  if (trunk.layers().empty()) {
    m_plain = std::move(head);
  } else {
    trunk.append(head);
    m_plain = std::move(trunk);
  }
}

const nn::Matrix& DqnQFunction::forward(const nn::Matrix& observations, bool training) {
  return m_dueling ? m_streams.forward(observations, training)[0] : m_plain.forward(observations, training);
}

void DqnQFunction::backward(const nn::Matrix& gradQ) {
  if (!m_dueling) {
    m_plain.backward(gradQ);
    return;
  }
  m_grad[0] = gradQ;
  m_streams.backward(m_grad);
}

std::vector<nn::Network*> DqnQFunction::parts() {
  if (m_dueling) return m_streams.parts();
  return {&m_plain};
}

void DqnQFunction::zeroGradients() {
  for (nn::Network* part : parts()) part->zeroGradients();
}

void DqnQFunction::clipGradientNorm(float maxNorm) {
  if (m_dueling)
    m_streams.clipGradientNorm(maxNorm);
  else
    nn::clipGradientNorm(m_plain.gradients(), maxNorm);
}

void DqnQFunction::copyFrom(const DqnQFunction& source) {
  if (m_dueling)
    m_streams.copyFrom(source.m_streams);
  else
    m_plain.copyFrom(source.m_plain);
}

void DqnQFunction::polyakUpdate(const DqnQFunction& source, float tau) {
  if (m_dueling)
    m_streams.polyakUpdate(source.m_streams, tau);
  else
    m_plain.polyakUpdate(source.m_plain, tau);
}

void DqnQFunction::setWorkers(const nn::SharedWorkerPool& pool) {
  if (m_dueling)
    m_streams.setWorkers(pool);
  else
    m_plain.setWorkers(pool);
}

void DqnQFunction::save(core::BinaryWriter& out) const {
  if (m_dueling)
    m_streams.save(out);
  else
    m_plain.save(out);
}

void DqnQFunction::load(core::BinaryReader& in) {
  if (m_dueling)
    m_streams.load(in);
  else
    m_plain.load(in);
}

}  // namespace dojo::rl
