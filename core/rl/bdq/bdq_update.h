#pragma once
// The BDQ update's arithmetic: the mean-over-branches (Double-)Q target and the importance-weighted
// per-branch TD loss with its gradient.

#include <vector>

#include <Eigen/Core>

#include "core/rl/bdq/bdq_config.h"

namespace dojo::rl {

/// y_i = r_i + γ·(1 − terminated_i)·(1/N)·Σ_d Q⁻_d(s′_i, a*_d) into `targets` (1 × batch), where
/// Q⁻_d = nextQTarget[d] (P_d × batch) and a*_d = argmax of nextQOnline[d] (Double Q) or of Q⁻_d itself
/// (nextQOnline == nullptr). Ties pick the lowest index.
void bdqTargets(const Eigen::VectorXf& rewards, const Eigen::VectorXf& terminated,
                const std::vector<Eigen::MatrixXf>& nextQTarget, const std::vector<Eigen::MatrixXf>* nextQOnline,
                float gamma, Eigen::MatrixXf& targets);

/// L = (1/B)·Σ_i w_i·(1/N)·Σ_d ℓ(Q_d(s_i, a_id) − y_i), ℓ the squared error or the Huber function
/// (threshold 1); `actions` holds a_id (N × batch), `weights` w_i (nullptr: all 1). Writes ∂L/∂Q_d into
/// gradQ[d] (zero except at the taken sub-actions) and the mean over branches of |y_i − Q_d(s_i, a_id)|
/// into tdErrors (the priorities' source); returns L.
float bdqLoss(const std::vector<Eigen::MatrixXf>& q, const Eigen::MatrixXf& actions, const Eigen::MatrixXf& targets,
              const Eigen::VectorXf* weights, BdqLoss loss, std::vector<Eigen::MatrixXf>& gradQ,
              Eigen::VectorXf& tdErrors);

}  // namespace dojo::rl
