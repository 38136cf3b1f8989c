// The branching dueling network (Tavakoli, Pardo & Kormushev 2018, "Action Branching Architectures
// for Deep Reinforcement Learning", AAAI; §3 and Fig. 1).
//  1. Trunk: the optional CNN of the extractor, then the shared MLP (every layer followed by the
//     activation, so the heads read activated features).
//  2. Heads: V(s) from the value MLP, A_d(s, ·) from branch d's MLP, all reading the trunk's output.
//  3. Aggregation per branch: Q_d(s, a) = V(s) + A_d(s, a) − (1/P_d) Σ_a′ A_d(s, a′).
//  4. Backward: ∂L/∂V = Σ_d Σ_a ∂L/∂Q_d(a); ∂L/∂A_d(a) = ∂L/∂Q_d(a) − (1/P_d) Σ_a′ ∂L/∂Q_d(a′);
//     the heads' input gradients are summed and scaled by trunkGradientScale (1/(N + 1) in BDQ,
//     which the paper uses to keep the trunk's step comparable to one head's).
#include "core/rl/common/branching_q_network.h"

#include <cmath>
#include <stdexcept>

#include "core/base/input_error.h"

namespace dojo::rl {
namespace {

// A head MLP: features → hidden → outputs (identity output).
nn::MlpSpec headSpec(int inputs, const std::vector<int>& hidden, int outputs, const BranchingQSpec& shape) {
  nn::MlpSpec spec;
  spec.inputSize = inputs;
  spec.hidden = hidden;
  spec.outputSize = outputs;
  spec.activation = shape.activation;
  spec.normalization = shape.normalization;
  spec.init = nn::Init::TorchDefault;
  return spec;
}

}  // namespace

BranchingQNetwork::BranchingQNetwork(const ExtractorSettings& features, const core::Space& observation,
                                     const BranchingQSpec& spec, core::Rng& rng)
    : m_spec(spec) {
  if (spec.branchSizes.empty()) throw std::invalid_argument("BranchingQNetwork needs at least one branch");
  // 1. The trunk: CNN (optional), then the shared layers, each activated.
  m_trunk = makeTrunk(features, observation, rng);
  int width = featureSize(m_trunk, observation);
  if (!spec.sharedArch.empty()) {
    nn::MlpSpec shared = headSpec(width, {}, spec.sharedArch.back(), spec);
    shared.hidden.assign(spec.sharedArch.begin(), spec.sharedArch.end() - 1);
    shared.outputActivation = spec.activation;
    nn::Network mlp(shared, rng);
    if (m_trunk.layers().empty()) {
      m_trunk = std::move(mlp);
      m_trunk.setInputGradientNeeded(false);
    } else {
      m_trunk.append(mlp);
    }
    width = spec.sharedArch.back();
  }
  // 2. The heads; without a trunk nothing needs their input gradient.
  const bool trunk = !m_trunk.layers().empty();
  m_value = nn::Network(headSpec(width, spec.valueArch, 1, spec), rng);
  m_value.setInputGradientNeeded(trunk);
  for (int size : spec.branchSizes) {
    m_branches.emplace_back(headSpec(width, spec.branchArch, size, spec), rng);
    m_branches.back().setInputGradientNeeded(trunk);
  }
  m_q.resize(m_branches.size());
}

const std::vector<nn::Matrix>& BranchingQNetwork::forward(const nn::Matrix& observations, bool training) {
  const nn::Matrix& features = m_trunk.layers().empty() ? observations : m_trunk.forward(observations, training);
  const nn::Matrix& value = m_value.forward(features, training);
  // 3. Q_d = V + A_d − mean A_d, per column.
  for (std::size_t d = 0; d < m_branches.size(); ++d) {
    const nn::Matrix& advantage = m_branches[d].forward(features, training);
    const Eigen::RowVectorXf offset = value.row(0) - advantage.colwise().mean();
    m_q[d] = advantage.rowwise() + offset;
  }
  return m_q;
}

void BranchingQNetwork::backward(const std::vector<nn::Matrix>& gradQ) {
  const bool trunk = !m_trunk.layers().empty();
  const Eigen::Index batch = gradQ.at(0).cols();
  m_gradValue.setZero(1, batch);
  // 4. Each branch: the centred gradient to its advantages, the column sums to V.
  for (std::size_t d = 0; d < m_branches.size(); ++d) {
    const Eigen::RowVectorXf sums = gradQ[d].colwise().sum();
    m_gradValue.row(0) += sums;
    m_gradAdvantage = gradQ[d].rowwise() - sums / static_cast<float>(gradQ[d].rows());
    const nn::Matrix& input = m_branches[d].backward(m_gradAdvantage);
    if (!trunk) continue;
    if (d == 0)
      m_gradFeatures = input;
    else
      m_gradFeatures += input;
  }
  const nn::Matrix& valueInput = m_value.backward(m_gradValue);
  if (!trunk) return;
  m_gradFeatures += valueInput;
  m_gradFeatures *= m_spec.trunkGradientScale;
  m_trunk.backward(m_gradFeatures);
}

std::vector<nn::Network*> BranchingQNetwork::parts() {
  std::vector<nn::Network*> out;
  if (!m_trunk.layers().empty()) out.push_back(&m_trunk);
  out.push_back(&m_value);
  for (auto& branch : m_branches) out.push_back(&branch);
  return out;
}

std::vector<const nn::Network*> BranchingQNetwork::parts() const {
  std::vector<const nn::Network*> out;
  if (!m_trunk.layers().empty()) out.push_back(&m_trunk);
  out.push_back(&m_value);
  for (const auto& branch : m_branches) out.push_back(&branch);
  return out;
}

void BranchingQNetwork::zeroGradients() {
  for (nn::Network* part : parts()) part->zeroGradients();
}

float BranchingQNetwork::clipGradientNorm(float maxNorm) {
  // One norm over all parts, as if their gradients were one vector.
  double squared = 0.0;
  for (nn::Network* part : parts()) squared += static_cast<double>(part->gradients().squaredNorm());
  const auto norm = static_cast<float>(std::sqrt(squared));
  if (maxNorm > 0.0f && norm > maxNorm) {
    const float scale = maxNorm / (norm + 1e-6f);
    for (nn::Network* part : parts()) part->gradients() *= scale;
  }
  return norm;
}

void BranchingQNetwork::copyFrom(const BranchingQNetwork& source) {
  const auto to = parts();
  const auto from = source.parts();
  if (to.size() != from.size()) throw std::invalid_argument("BranchingQNetwork::copyFrom: different shapes");
  for (std::size_t k = 0; k < to.size(); ++k) to[k]->copyFrom(*from[k]);
}

void BranchingQNetwork::polyakUpdate(const BranchingQNetwork& source, float tau) {
  const auto to = parts();
  const auto from = source.parts();
  if (to.size() != from.size()) throw std::invalid_argument("BranchingQNetwork::polyakUpdate: different shapes");
  for (std::size_t k = 0; k < to.size(); ++k) to[k]->polyakUpdate(*from[k], tau);
}

void BranchingQNetwork::setWorkers(const nn::SharedWorkerPool& pool) {
  for (nn::Network* part : parts()) part->setWorkers(pool);
}

void BranchingQNetwork::save(core::BinaryWriter& out) const {
  const auto all = parts();
  out.write<std::uint32_t>(static_cast<std::uint32_t>(all.size()));
  for (const nn::Network* part : all) part->save(out);
}

void BranchingQNetwork::load(core::BinaryReader& in) {
  const auto all = parts();
  if (in.read<std::uint32_t>() != static_cast<std::uint32_t>(all.size())) in.corrupt("BDQ network part count");
  for (nn::Network* part : all) part->load(in);
}

}  // namespace dojo::rl
