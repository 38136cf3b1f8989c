#pragma once
// DQN's Q-function: one network to a value per action, or Stable-Baselines' dueling streams.

#include <vector>

#include "core/base/binary_io.h"
#include "core/nn/network.h"
#include "core/nn/optimizer.h"
#include "core/rl/common/branching_q_network.h"

namespace dojo::rl {

struct DqnConfig;

/// Plain: the extractor's trunk (when it has one), then the net_arch MLP to one Q per action.
/// Dueling (Wang et al. 2016, as stable-baselines' deepq policies build it): from the extractor's
/// features, an advantage stream and a value stream, each its own net_arch MLP, combined as
/// Q = V + A − mean A; a CNN trunk is shared and gets both streams' gradients in full. The dueling
/// form is a one-branch BranchingQNetwork without shared layers.
class DqnQFunction {
 public:
  DqnQFunction() = default;
  DqnQFunction(const DqnConfig& config, const core::Space& observation, int actions, core::Rng& rng);

  /// Q (actions × batch); valid until the next forward.
  const nn::Matrix& forward(const nn::Matrix& observations, bool training = false);
  /// Backward for the last forward from ∂L/∂Q; accumulates gradients.
  void backward(const nn::Matrix& gradQ);
  /// The networks holding parameters (one when plain), in a fixed order.
  std::vector<nn::Network*> parts();
  void zeroGradients();
  /// One global gradient-norm clip over every part.
  void clipGradientNorm(float maxNorm);
  void copyFrom(const DqnQFunction& source);
  void polyakUpdate(const DqnQFunction& source, float tau);
  void setWorkers(const nn::SharedWorkerPool& pool);

  bool dueling() const { return m_dueling; }
  /// The plain network (empty when dueling), for export and tests.
  const nn::Network& plain() const { return m_plain; }

  /// Plain: exactly the network's own format (so older checkpoints load); dueling: the branching network's.
  void save(core::BinaryWriter& out) const;
  void load(core::BinaryReader& in);

 private:
  bool m_dueling = false;
  nn::Network m_plain;
  BranchingQNetwork m_streams;
  std::vector<nn::Matrix> m_grad;
};

}  // namespace dojo::rl
