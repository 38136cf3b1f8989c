#include "core/env/clip_reward_env.h"

namespace dojo::core {

double rewardSign(double reward) { return reward > 0.0 ? 1.0 : (reward < 0.0 ? -1.0 : 0.0); }

void ClipRewardEnv::reset(std::optional<std::uint64_t> seed, Eigen::VectorXf& observation) {
  passWeights();
  m_inner->reset(seed, observation);
}

void ClipRewardEnv::step(const Eigen::VectorXf& action, StepResult& out) {
  passWeights();
  m_inner->step(action, out);
  out.reward = rewardSign(out.reward);
}

}  // namespace dojo::core
