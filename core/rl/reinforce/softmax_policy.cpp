// The categorical policy of the policy-gradient learners.
//  1. π(·|s) = softmax(z), z = MLP(s); the MLP is Linear → [LayerNorm] → ReLU per hidden layer.
//  2. The gradient of L = −Σ_t w_t log π(a_t|s_t) with respect to the logits is
//     w_t · (π(·|s_t) − onehot(a_t)); it is pushed back through the MLP and AdamW takes one step.
#include "core/rl/reinforce/softmax_policy.h"

#include <cmath>

namespace dojo::rl {

nn::MlpSpec mlpSpecOf(const SoftmaxNetworkSpec& spec) {
  nn::MlpSpec mlp;
  mlp.inputSize = spec.inputs;
  mlp.hidden = spec.hidden;
  mlp.outputSize = spec.outputs;
  mlp.activation = spec.activation;
  mlp.normalization = spec.normalization;
  mlp.init = nn::Init::TorchDefault;
  return mlp;
}

nn::Network makeSoftmaxNetwork(const SoftmaxNetworkSpec& spec, core::Rng& rng) {
  nn::Network network;
  if (!spec.trunk) {
    network = nn::Network(mlpSpecOf(spec), rng);
  } else {
    // The CNN first, then the MLP over its features.
    network.setInputGradientNeeded(false);
    network.add(std::make_unique<nn::ImageFeaturesLayer>(*spec.trunk));
    network.layers().front()->initialize(rng, nn::Init::TorchDefault, 1.0f);
    nn::MlpSpec head = mlpSpecOf(spec);
    head.inputSize = network.outputSize();
    network.append(nn::Network(head, rng));
  }
  if (spec.learnerThreads > 1) network.setWorkers(std::make_shared<nn::WorkerPool>(spec.learnerThreads));
  return network;
}

nn::OptimizerOptions adamWOf(const SoftmaxNetworkSpec& spec) {
  nn::OptimizerOptions options;
  options.kind = nn::OptimizerOptions::Kind::AdamW;
  options.learningRate = spec.learningRate;
  options.weightDecay = spec.weightDecay;
  return options;
}

void softmaxColumns(const Eigen::MatrixXf& logits, Eigen::MatrixXf& out) {
  out.resize(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const float top = logits.col(j).maxCoeff();
    out.col(j) = (logits.col(j).array() - top).exp();
    out.col(j) /= out.col(j).sum();
  }
}

SoftmaxPolicy::SoftmaxPolicy(const SoftmaxNetworkSpec& spec, core::Rng& rng)
    : m_network(makeSoftmaxNetwork(spec, rng)),
      m_optimizer(adamWOf(spec), static_cast<int>(m_network.parameters().size())) {}

const Eigen::MatrixXf& SoftmaxPolicy::probabilities(const Eigen::MatrixXf& observations) {
  softmaxColumns(m_network.forward(observations, false), m_probabilities);
  return m_probabilities;
}

void SoftmaxPolicy::sample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions) {
  // Inverse-CDF draw per column.
  const Eigen::MatrixXf& p = probabilities(observations);
  actions.resize(1, observations.cols());
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    const double u = rng.uniform();
    double cumulative = 0.0;
    Eigen::Index chosen = p.rows() - 1;
    for (Eigen::Index a = 0; a < p.rows(); ++a) {
      cumulative += p(a, j);
      if (u < cumulative) {
        chosen = a;
        break;
      }
    }
    actions(0, j) = static_cast<float>(chosen);
  }
}

void SoftmaxPolicy::greedy(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions) {
  const Eigen::MatrixXf& z = m_network.forward(observations, false);
  actions.resize(1, observations.cols());
  for (Eigen::Index j = 0; j < z.cols(); ++j) {
    Eigen::Index best = 0;
    z.col(j).maxCoeff(&best);
    actions(0, j) = static_cast<float>(best);
  }
}

double SoftmaxPolicy::step(const Eigen::MatrixXf& observations, const Eigen::VectorXi& actions,
                           const Eigen::VectorXf& weights, double& meanEntropy) {
  // Forward in training mode, then the loss and its logit gradient per column.
  softmaxColumns(m_network.forward(observations, true), m_probabilities);
  m_gradLogits = m_probabilities;
  double loss = 0.0, entropy = 0.0;
  for (Eigen::Index t = 0; t < observations.cols(); ++t) {
    const int a = actions[t];
    loss -= static_cast<double>(weights[t]) * std::log(std::max(m_probabilities(a, t), 1e-30f));
    for (Eigen::Index k = 0; k < m_probabilities.rows(); ++k) {
      const float p = m_probabilities(k, t);
      if (p > 0.0f) entropy -= static_cast<double>(p) * std::log(static_cast<double>(p));
    }
    m_gradLogits(a, t) -= 1.0f;
    m_gradLogits.col(t) *= weights[t];
  }
  meanEntropy = observations.cols() > 0 ? entropy / static_cast<double>(observations.cols()) : 0.0;

  // Backward and one AdamW step.
  m_network.zeroGradients();
  m_network.backward(m_gradLogits);
  m_optimizer.step(m_network.parameters(), m_network.gradients());
  return loss;
}

void SoftmaxPolicy::save(core::BinaryWriter& out) const {
  m_network.save(out);
  m_optimizer.save(out);
}

void SoftmaxPolicy::load(core::BinaryReader& in) {
  m_network.load(in);
  m_optimizer.load(in);
}

}  // namespace dojo::rl
