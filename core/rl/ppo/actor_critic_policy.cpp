#include "core/rl/ppo/actor_critic_policy.h"

#include <cmath>

namespace dojo::rl {

namespace {

// One MLP of the policy: hidden layers, then a linear head with its own orthogonal gain.
nn::MlpSpec mlpSpec(const ActorCriticSpec& spec, const std::vector<int>& hidden, int inputSize, int outputSize,
                    float outputGain) {
  nn::MlpSpec mlp;
  mlp.inputSize = inputSize;
  mlp.hidden = hidden;
  mlp.outputSize = outputSize;
  mlp.activation = spec.activation;
  mlp.init = spec.orthoInit ? nn::Init::Orthogonal : nn::Init::TorchDefault;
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
