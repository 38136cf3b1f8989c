// The BDQ target and loss (Tavakoli, Pardo & Kormushev 2018, §3.2, eq. 6–7; the gripper seed's
// bdq_sb settings, spec §4).
//  1. Target: one scalar per transition, shared by every branch: the reward plus the discounted
//     mean over branches of the target network's value of each branch's greedy sub-action; with
//     Double Q the online network picks the sub-action (van Hasselt et al. 2016 per branch).
//  2. Loss: the per-branch TD errors δ_id = Q_d(s_i, a_id) − y_i, each through ℓ (squared or Huber),
//     averaged over branches, weighted by the importance weight w_i and averaged over the batch.
//  3. Gradient: ∂L/∂Q_d(s_i, a_id) = w_i·ℓ′(δ_id)/(B·N); other sub-actions get 0.
#include "core/rl/bdq/bdq_update.h"

#include <cmath>

namespace dojo::rl {

void bdqTargets(const Eigen::VectorXf& rewards, const Eigen::VectorXf& terminated,
                const std::vector<Eigen::MatrixXf>& nextQTarget, const std::vector<Eigen::MatrixXf>* nextQOnline,
                float gamma, Eigen::MatrixXf& targets) {
  const std::size_t branches = nextQTarget.size();
  const Eigen::Index batch = nextQTarget.at(0).cols();
  targets.resize(1, batch);
  for (Eigen::Index i = 0; i < batch; ++i) {
    // 1. Mean over branches of Q⁻_d at the chosen next sub-action.
    double sum = 0.0;
    for (std::size_t d = 0; d < branches; ++d) {
      Eigen::Index best = 0;
      if (nextQOnline)
        (*nextQOnline)[d].col(i).maxCoeff(&best);
      else
        nextQTarget[d].col(i).maxCoeff(&best);
      sum += nextQTarget[d](best, i);
    }
    const auto nextValue = static_cast<float>(sum / static_cast<double>(branches));
    targets(0, i) = rewards[i] + (1.0f - terminated[i]) * gamma * nextValue;
  }
}

float bdqLoss(const std::vector<Eigen::MatrixXf>& q, const Eigen::MatrixXf& actions, const Eigen::MatrixXf& targets,
              const Eigen::VectorXf* weights, BdqLoss loss, std::vector<Eigen::MatrixXf>& gradQ,
              Eigen::VectorXf& tdErrors) {
  const std::size_t branches = q.size();
  const Eigen::Index batch = targets.cols();
  const float scale = 1.0f / static_cast<float>(static_cast<double>(batch) * static_cast<double>(branches));
  gradQ.resize(branches);
  for (std::size_t d = 0; d < branches; ++d) gradQ[d].setZero(q[d].rows(), batch);
  tdErrors.resize(batch);
  double total = 0.0;
  for (Eigen::Index i = 0; i < batch; ++i) {
    const float w = weights ? (*weights)[i] : 1.0f;
    double absSum = 0.0;
    for (std::size_t d = 0; d < branches; ++d) {
      // 2–3. ℓ(δ) and ℓ′(δ) of the taken sub-action.
      const auto a = static_cast<Eigen::Index>(actions(static_cast<Eigen::Index>(d), i));
      const float delta = q[d](a, i) - targets(0, i);
      const float magnitude = std::abs(delta);
      float value, slope;
      if (loss == BdqLoss::Mse || magnitude < 1.0f) {
        value = loss == BdqLoss::Mse ? delta * delta : 0.5f * delta * delta;
        slope = loss == BdqLoss::Mse ? 2.0f * delta : delta;
      } else {
        value = magnitude - 0.5f;
        slope = delta > 0.0f ? 1.0f : -1.0f;
      }
      total += static_cast<double>(w) * static_cast<double>(value);
      gradQ[d](a, i) = w * slope * scale;
      absSum += static_cast<double>(magnitude);
    }
    tdErrors[i] = static_cast<float>(absSum / static_cast<double>(branches));
  }
  return static_cast<float>(total * static_cast<double>(scale));
}

}  // namespace dojo::rl
