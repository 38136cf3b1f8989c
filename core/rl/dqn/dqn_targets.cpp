// DQN targets (Mnih et al. 2015, eq. 3) and Double DQN targets (van Hasselt, Guez & Silver 2016,
// eq. 4): the online network picks the next action, the target network scores it.
#include "core/rl/dqn/dqn_targets.h"

namespace dojo::rl {

void dqnTargets(const Eigen::VectorXf& rewards, const Eigen::VectorXf& terminated, const Eigen::MatrixXf& nextQTarget,
                const Eigen::MatrixXf* nextQOnline, float gamma, Eigen::MatrixXf& targets) {
  const Eigen::Index batch = nextQTarget.cols();
  targets.resize(1, batch);
  for (Eigen::Index i = 0; i < batch; ++i) {
    // Next-state value: the target's own maximum, or its value at the online network's argmax.
    Eigen::Index best = 0;
    float nextValue;
    if (nextQOnline) {
      nextQOnline->col(i).maxCoeff(&best);
      nextValue = nextQTarget(best, i);
    } else {
      nextValue = nextQTarget.col(i).maxCoeff();
    }
    targets(0, i) = rewards[i] + (1.0f - terminated[i]) * gamma * nextValue;
  }
}

}  // namespace dojo::rl
