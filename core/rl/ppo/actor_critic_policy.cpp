#include "core/rl/ppo/actor_critic_policy.h"

#include <cmath>

#include "core/nn/linear_layer.h"

namespace dojo::rl {

namespace {

// ML-Agents' linear_layer with KaimingHeNormal (nonlinearity "linear", mode fan_in): weights
// N(0, 1/fan_in) times `gain`, zero bias; drawn column by column from `rng`.
void kaimingNormal(nn::LinearLayer& layer, float gain, core::Rng& rng) {
  auto& weight = layer.weight();
  const double stddev = gain / std::sqrt(static_cast<double>(weight.cols()));
  for (Eigen::Index c = 0; c < weight.cols(); ++c)
    for (Eigen::Index r = 0; r < weight.rows(); ++r) weight(r, c) = static_cast<float>(rng.normal(0.0, stddev));
  layer.bias().setZero();
}

// ML-Agents' scheme over an MLP built with Xavier-uniform weights: every Linear but the last is
// re-drawn Kaiming-normal with gain 1, the last with `headGain` (0 keeps the Xavier-uniform head).
void applyMlAgentsInit(nn::Network& network, float headGain, core::Rng& rng) {
  std::vector<nn::LinearLayer*> linears;
  for (const auto& layer : network.layers())
    if (auto* linear = dynamic_cast<nn::LinearLayer*>(layer.get())) linears.push_back(linear);
  for (std::size_t k = 0; k < linears.size(); ++k) {
    const bool head = k + 1 == linears.size();
    if (!head)
      kaimingNormal(*linears[k], 1.0f, rng);
    else if (headGain > 0.0f)
      kaimingNormal(*linears[k], headGain, rng);
  }
}

// One MLP of the policy: hidden layers, then a linear head with its own orthogonal gain.
nn::MlpSpec mlpSpec(const ActorCriticSpec& spec, const std::vector<int>& hidden, int inputSize, int outputSize,
                    float outputGain) {
  nn::MlpSpec mlp;
  mlp.inputSize = inputSize;
  mlp.hidden = hidden;
  mlp.outputSize = outputSize;
  mlp.activation = spec.activation;
  mlp.init = spec.mlagentsInit ? nn::Init::XavierUniform
             : spec.orthoInit  ? nn::Init::Orthogonal
                               : nn::Init::TorchDefault;
  mlp.hiddenGain = std::sqrt(2.0f);
  mlp.outputGain = outputGain;
  return mlp;
}

}  // namespace

ActorCriticPolicy::ActorCriticPolicy(const ActorCriticSpec& spec, const core::Space& observationSpace,
                                     const core::Space& actionSpace, core::Rng& rng)
    : m_distribution(makeDistribution(actionSpace)) {
  // Actor first, then critic, so the initialization stream has a fixed order.
  const int inputSize = observationSpace.flatSize();
  m_actor = nn::Network(mlpSpec(spec, spec.piLayers, inputSize, m_distribution->networkOutputSize(), 0.01f), rng);
  m_critic = nn::Network(mlpSpec(spec, spec.vfLayers, inputSize, 1, 1.0f), rng);
  // ML-Agents' initialization re-draws the Kaiming-normal layers (actor, then critic); its value
  // head keeps the Xavier-uniform draw, its policy head gets gain 0.2 (Gaussian) or 0.1 (logits).
  if (spec.mlagentsInit) {
    const bool gaussian = m_distribution->freeParameterCount() > 0;
    applyMlAgentsInit(m_actor, gaussian ? 0.2f : 0.1f, rng);
    applyMlAgentsInit(m_critic, 0.0f, rng);
  }
  m_logStd.setConstant(m_distribution->freeParameterCount(), spec.logStdInit);
  m_logStdGradient.setZero(m_logStd.size());
}

void ActorCriticPolicy::sample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions,
                               Eigen::VectorXf& values, Eigen::VectorXf& logProbs) {
  m_distribution->setParameters(m_actor.forward(observations, false), m_logStd);
  m_distribution->sample(rng, actions);
  m_distribution->logProb(actions, logProbs);
  predictValues(observations, values);
}

void ActorCriticPolicy::mode(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  m_distribution->setParameters(m_actor.forward(observations, false), m_logStd);
  m_distribution->mode(actions);
}

void ActorCriticPolicy::predictValues(const Eigen::MatrixXf& observations, Eigen::VectorXf& values) {
  values = m_critic.forward(observations, false).row(0).transpose();
}

void ActorCriticPolicy::evaluateActions(const Eigen::MatrixXf& observations, const Eigen::MatrixXf& actions,
                                        Eigen::VectorXf& values, Eigen::VectorXf& logProbs, Eigen::VectorXf& entropy) {
  m_distribution->setParameters(m_actor.forward(observations, true), m_logStd);
  m_distribution->logProb(actions, logProbs);
  m_distribution->entropy(entropy);
  values = m_critic.forward(observations, true).row(0).transpose();
}

void ActorCriticPolicy::backward(const Eigen::MatrixXf& actions, const Eigen::VectorXf& dValues,
                                 const Eigen::VectorXf& dLogProbs, const Eigen::VectorXf& dEntropy) {
  // Actor: distribution head gradient (and log σ), then through the MLP.
  m_distribution->backward(actions, dLogProbs, dEntropy, m_distributionGradient, m_logStdGradient);
  m_actor.backward(m_distributionGradient);
  // Critic: ∂L/∂V is the gradient of its single output row.
  m_valueGradient.resize(1, dValues.size());
  m_valueGradient.row(0) = dValues.transpose();
  m_critic.backward(m_valueGradient);
}

void ActorCriticPolicy::zeroGradients() {
  m_actor.zeroGradients();
  m_critic.zeroGradients();
  m_logStdGradient.setZero();
}

double ActorCriticPolicy::gradientNorm() const {
  // Networks expose their gradients only through non-const access; the norm does not modify them.
  auto& self = const_cast<ActorCriticPolicy&>(*this);
  const double squared = static_cast<double>(self.m_actor.gradients().squaredNorm()) +
                         static_cast<double>(self.m_critic.gradients().squaredNorm()) +
                         static_cast<double>(m_logStdGradient.squaredNorm());
  return std::sqrt(squared);
}

void ActorCriticPolicy::scaleGradients(float factor) {
  m_actor.gradients() *= factor;
  m_critic.gradients() *= factor;
  m_logStdGradient *= factor;
}

void ActorCriticPolicy::save(core::BinaryWriter& out) const {
  m_actor.save(out);
  m_critic.save(out);
  out.writeMatrix(m_logStd);
}

void ActorCriticPolicy::load(core::BinaryReader& in) {
  m_actor.load(in);
  m_critic.load(in);
  m_logStd = in.readMatrix<Eigen::VectorXf>(m_logStd.size(), 1);
}

}  // namespace dojo::rl
