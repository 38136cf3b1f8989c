#pragma once
// The one-step Q-learning targets of DQN and Double DQN.

#include <Eigen/Core>

namespace dojo::rl {

/// Writes y_i = r_i + γ·(1 − terminated_i)·Q̄(s′_i, a*_i) into `targets` (1 × batch), with
/// Q̄ = nextQTarget (actions × batch). Plain DQN (nextQOnline == nullptr) takes a* = argmax Q̄(s′);
/// Double DQN takes a* = argmax of the online network's nextQOnline (actions × batch). Ties pick
/// the lowest index.
void dqnTargets(const Eigen::VectorXf& rewards, const Eigen::VectorXf& terminated, const Eigen::MatrixXf& nextQTarget,
                const Eigen::MatrixXf* nextQOnline, float gamma, Eigen::MatrixXf& targets);

}  // namespace dojo::rl
