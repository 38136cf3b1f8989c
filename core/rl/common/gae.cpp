#include "core/rl/common/gae.h"

namespace dojo::rl {

void computeGae(const Eigen::MatrixXf& rewards, const Eigen::MatrixXf& values, const Eigen::MatrixXf& episodeStarts,
                const Eigen::VectorXf& lastValues, const Eigen::VectorXf& lastDones, float gamma, float gaeLambda,
                Eigen::MatrixXf& advantages, Eigen::MatrixXf& returns) {
  const Eigen::Index agents = rewards.rows();
  const Eigen::Index steps = rewards.cols();
  advantages.resize(agents, steps);
  returns.resize(agents, steps);
  for (Eigen::Index i = 0; i < agents; ++i) {
    // Walk backwards: A_t = δ_t + γλ·(1 − start_{t+1})·A_{t+1}, δ_t = r_t + γ·(1 − start_{t+1})·V_{t+1} − V_t,
    // where the step after the last one uses the rollout's final values and done flags.
    float nextAdvantage = 0.0f;
    for (Eigen::Index t = steps - 1; t >= 0; --t) {
      const bool last = t == steps - 1;
      const float nextNonTerminal = 1.0f - (last ? lastDones(i) : episodeStarts(i, t + 1));
      const float nextValue = last ? lastValues(i) : values(i, t + 1);
      const float delta = rewards(i, t) + gamma * nextValue * nextNonTerminal - values(i, t);
      nextAdvantage = delta + gamma * gaeLambda * nextNonTerminal * nextAdvantage;
      advantages(i, t) = nextAdvantage;
    }
  }
  // λ-returns are the critic's regression targets.
  returns = advantages + values;
}

}  // namespace dojo::rl
