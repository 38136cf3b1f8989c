#pragma once
// The action-branching dueling network of BDQ: a shared trunk, one advantage head per action
// branch and a state-value head, combined per branch as Q_d = V + A_d − mean A_d.

#include <vector>

#include "core/base/binary_io.h"
#include "core/base/rng.h"
#include "core/env/space.h"
#include "core/nn/network.h"
#include "core/nn/optimizer.h"
#include "core/rl/common/feature_extractor.h"

namespace dojo::rl {

/// The shape of a branching network.
struct BranchingQSpec {
  /// Widths of the shared trunk after the optional CNN (empty: the heads read the features directly).
  std::vector<int> sharedArch = {64, 64};
  /// Hidden widths of each advantage head.
  std::vector<int> branchArch = {32};
  /// Hidden widths of the value head.
  std::vector<int> valueArch = {32};
  /// Sub-actions of each branch (≥ 1 branch, each ≥ 1).
  std::vector<int> branchSizes;
  nn::Activation activation = nn::Activation::Relu;
  /// Normalization after each hidden linear layer of the shared trunk and the heads.
  nn::Normalization normalization = nn::Normalization::None;
  /// Factor on the gradient that reaches the trunk from its N + 1 heads (BDQ: 1/(N + 1)).
  float trunkGradientScale = 1.0f;
};

/// Q-values of every branch for a batch; parts are separate nn::Networks with their own flat
/// parameter vectors, updated together (one optimizer each, one global gradient norm).
class BranchingQNetwork {
 public:
  BranchingQNetwork() = default;
  /// Builds the trunk (CNN of `features`, then the shared MLP), the value head and the advantage heads from `rng`.
  BranchingQNetwork(const ExtractorSettings& features, const core::Space& observation, const BranchingQSpec& spec,
                    core::Rng& rng);

  /// Q_d (branchSizes[d] × batch) for every branch; valid until the next forward.
  const std::vector<nn::Matrix>& forward(const nn::Matrix& observations, bool training = false);
  /// Backward for the last forward from ∂L/∂Q_d per branch; accumulates every part's gradients.
  void backward(const std::vector<nn::Matrix>& gradQ);

  /// The parts in a fixed order (trunk when it has layers, value head, advantage heads).
  std::vector<nn::Network*> parts();
  std::vector<const nn::Network*> parts() const;
  void zeroGradients();
  /// Scales every part's gradient so their joint L2 norm is at most maxNorm; returns the norm before.
  float clipGradientNorm(float maxNorm);
  /// Copies every part's parameters from a network of the same shape.
  void copyFrom(const BranchingQNetwork& source);
  /// this ← (1 − tau)·this + tau·source, part by part.
  void polyakUpdate(const BranchingQNetwork& source, float tau);
  void setWorkers(const nn::SharedWorkerPool& pool);

  int branches() const { return static_cast<int>(m_branches.size()); }
  const BranchingQSpec& spec() const { return m_spec; }

  void save(core::BinaryWriter& out) const;
  void load(core::BinaryReader& in);

 private:
  BranchingQSpec m_spec;
  nn::Network m_trunk;
  nn::Network m_value;
  std::vector<nn::Network> m_branches;
  std::vector<nn::Matrix> m_q;
  nn::Matrix m_gradFeatures, m_gradValue, m_gradAdvantage;
};

}  // namespace dojo::rl
