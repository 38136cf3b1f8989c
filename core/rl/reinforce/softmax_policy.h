#pragma once
// A categorical policy π(a|s) = softmax(MLP(s)) with its own AdamW optimizer, shared by the
// policy-gradient learners (REINFORCE, A2C); over image observations an optional CNN trunk sits
// before the MLP.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/base/binary_io.h"
#include "core/base/rng.h"
#include "core/nn/network.h"
#include "core/nn/optimizer.h"
#include "core/params/param_binding.h"
#include "core/rl/common/feature_extractor.h"

namespace dojo::rl {

/// The network and optimizer settings of a softmax policy or a value network.
struct SoftmaxNetworkSpec {
  /// Input features (≥ 1).
  int inputs = 1;
  /// Outputs: actions for a policy, 1 for a value network (≥ 1).
  int outputs = 1;
  /// Hidden widths; empty for a single linear layer.
  std::vector<int> hidden = {100};
  /// Normalization between each hidden Linear layer and its activation.
  nn::Normalization normalization = nn::Normalization::LayerNorm;
  /// Hidden activation.
  nn::Activation activation = nn::Activation::Relu;
  /// AdamW step size (> 0).
  double learningRate = 1e-3;
  /// AdamW decoupled weight decay (≥ 0).
  double weightDecay = 0.01;
  /// A CNN trunk over the image observation before the MLP (the MLP then reads its features).
  std::optional<nn::ImageFeaturesSpec> trunk;
  /// Threads each minibatch is split over (1: single-threaded).
  int learnerThreads = 1;
};

/// The network and AdamW settings of the softmax learners (REINFORCE's policy, A2C's actor and
/// critic), declared once; the defaults are the maze experiment's tuned 2-layer values. A config
/// derives from it and calls describeOptimizer() and describeNetwork() where the keys belong. The
/// extractor keys (ExtractorSettings) put a CNN trunk in front of each network.
struct SoftmaxLearnerSettings : ExtractorSettings {
  /// AdamW step size (learning_rate, > 0).
  double learningRate = 1e-3;
  /// AdamW decoupled weight decay (weight_decay, ≥ 0).
  double weightDecay = 0.01;
  /// Hidden layer widths; empty for the 1-layer (linear) variant (net_arch).
  std::vector<int> netArch = {100};
  /// Normalization after each hidden Linear layer (normalization).
  nn::Normalization normalization = nn::Normalization::LayerNorm;
  /// Hidden activation (activation_fn).
  nn::Activation activationFn = nn::Activation::Relu;

  /// The spec of a network with these settings over `observation`; a CNN extractor on a space that is
  /// not an image throws core::InputError naming the key.
  SoftmaxNetworkSpec networkSpec(const core::Space& observation, int outputs) const {
    SoftmaxNetworkSpec spec{.inputs = observation.flatSize(),
                            .outputs = outputs,
                            .hidden = netArch,
                            .normalization = normalization,
                            .activation = activationFn,
                            .learningRate = learningRate,
                            .weightDecay = weightDecay,
                            .trunk = std::nullopt,
                            .learnerThreads = learnerThreads};
    if (usesCnn()) spec.trunk = imageFeaturesSpec(*this, observation);
    return spec;
  }
  /// learning_rate (Live) and weight_decay (group "Optimizer").
  template <class Binder>
  void describeOptimizer(Binder& b) {
    b.field(learningRate, {.key = "learning_rate",
                           .label = "Learning rate",
                           .help = "AdamW step size.",
                           .min = 1e-7,
                           .max = 1.0,
                           .logScale = true,
                           .group = "Optimizer",
                           .when = core::ApplyWhen::Live});
    b.field(weightDecay, {.key = "weight_decay",
                          .label = "Weight decay",
                          .help = "AdamW decoupled weight decay per step.",
                          .min = 0.0,
                          .max = 1.0,
                          .group = "Optimizer"});
  }
  /// net_arch, normalization and activation_fn (group "Network").
  template <class Binder>
  void describeNetwork(Binder& b) {
    b.field(netArch, {.key = "net_arch",
                      .label = "Hidden layers",
                      .help = "Hidden layer widths of the networks; empty for single linear layers.",
                      .min = 1,
                      .max = 4096,
                      .group = "Network"});
    b.enumField(normalization,
                {.key = "normalization",
                 .label = "Normalization",
                 .help = "Normalization after each hidden linear layer.",
                 .group = "Network"},
                nn::normalizationChoices({nn::Normalization::None, nn::Normalization::LayerNorm}));
    b.enumField(activationFn,
                {.key = "activation_fn", .label = "Activation", .help = "Hidden-layer activation.", .group = "Network"},
                nn::activationChoices({nn::Activation::Relu, nn::Activation::Tanh}));
    describeExtractor(b);
  }
};

/// The MLP of a spec (without its trunk), with PyTorch's default initialization.
nn::MlpSpec mlpSpecOf(const SoftmaxNetworkSpec& spec);
/// The whole network of a spec: the trunk (when there is one, never computing an input gradient)
/// followed by the MLP, initialized from `rng` in layer order, split over `learnerThreads` threads.
nn::Network makeSoftmaxNetwork(const SoftmaxNetworkSpec& spec, core::Rng& rng);
/// AdamW options with the spec's learning rate and weight decay.
nn::OptimizerOptions adamWOf(const SoftmaxNetworkSpec& spec);

/// softmax(MLP(s)) over Discrete actions. act/greedy run in inference mode on member buffers;
/// step() takes one AdamW step on L = −Σ_t w_t · log π(a_t | s_t).
class SoftmaxPolicy {
 public:
  SoftmaxPolicy() = default;
  /// Builds and initializes the network from `rng`.
  SoftmaxPolicy(const SoftmaxNetworkSpec& spec, core::Rng& rng);

  /// Samples one action per column of `observations` (features × agents) into `actions` (1 × agents).
  void sample(const Eigen::MatrixXf& observations, core::Rng& rng, Eigen::MatrixXf& actions);
  /// The most probable action per column; no randomness.
  void greedy(const Eigen::MatrixXf& observations, Eigen::MatrixXf& actions);
  /// Action probabilities per column (actions × batch), inference mode; valid until the next call.
  const Eigen::MatrixXf& probabilities(const Eigen::MatrixXf& observations);
  /// One AdamW step on L = −Σ_t weights_t · log π(actions_t | observations_t) over the columns;
  /// returns L and writes the mean entropy of π over the batch.
  double step(const Eigen::MatrixXf& observations, const Eigen::VectorXi& actions, const Eigen::VectorXf& weights,
              double& meanEntropy);
  /// Changes the step size (live edits).
  void setLearningRate(double learningRate) { m_optimizer.setLearningRate(learningRate); }

  /// The network (for export and tests).
  const nn::Network& network() const { return m_network; }
  nn::Network& network() { return m_network; }

  /// Writes the network and the optimizer moments.
  void save(core::BinaryWriter& out) const;
  /// Reads save() output of a policy with the same architecture; throws core::InputError otherwise.
  void load(core::BinaryReader& in);

 private:
  nn::Network m_network;
  nn::Optimizer m_optimizer{nn::OptimizerOptions{}, 0};
  Eigen::MatrixXf m_probabilities;
  Eigen::MatrixXf m_gradLogits;
};

/// Column-wise softmax of `logits` into `out` (numerically stable).
void softmaxColumns(const Eigen::MatrixXf& logits, Eigen::MatrixXf& out);

}  // namespace dojo::rl
