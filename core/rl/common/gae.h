#pragma once
// Generalized advantage estimation (Schulman et al. 2016, "High-Dimensional Continuous Control
// Using Generalized Advantage Estimation"), with SB3's episode-start bookkeeping.

#include <Eigen/Core>

namespace dojo::rl {

/// Computes GAE(λ) advantages and λ-returns for a rollout of nSteps steps of nAgents agents.
/// Every matrix is nAgents × nSteps (one column per step). `episodeStarts(i, t)` is 1 when
/// observation t of agent i began a new episode, so nothing is bootstrapped across it;
/// `lastValues` are V(s_T) of the observations after the last step and `lastDones` are 1 where
/// the last step ended an episode. Rewards must already include any truncation bootstrap.
/// Writes advantages and returns = advantages + values (resized only when shapes change).
void computeGae(const Eigen::MatrixXf& rewards, const Eigen::MatrixXf& values, const Eigen::MatrixXf& episodeStarts,
                const Eigen::VectorXf& lastValues, const Eigen::VectorXf& lastDones, float gamma, float gaeLambda,
                Eigen::MatrixXf& advantages, Eigen::MatrixXf& returns);

}  // namespace dojo::rl
