// The SAC actor loss (Haarnoja et al. 2018, eq. 7 with the reparameterization of eq. 11):
//  1. Q_k(s, a) is evaluated on [s; a] for a sampled from the current policy.
//  2. The minimum of the two critics is taken per sample; its gradient goes to the critic that
//     was smaller (ties go to Q₁, as torch.min does).
//  3. ∂J/∂a = −(1/B) · ∂Q_min/∂a, read from the rows of the critic's input gradient that hold a.
//  4. ∂J/∂log π = α/B; the squashed Gaussian turns both into ∂J/∂μ and ∂J/∂log σ.
#include "core/rl/sac/sac_actor_objective.h"

namespace dojo::rl {

float SacActorObjective::evaluate(const Eigen::MatrixXf& observations, const SquashedGaussian& policy, float alpha,
                                  nn::Network& q1, nn::Network& q2, Eigen::MatrixXf& gradActorOutput) {
  const Eigen::Index obsSize = observations.rows();
  const Eigen::Index batch = observations.cols();
  const Eigen::MatrixXf& actions = policy.actions();
  const Eigen::Index actSize = actions.rows();
  const float invBatch = 1.0f / static_cast<float>(batch);

  // Critic input [s; a]; both critics keep a pointer to it until their backward.
  m_criticInput.resize(obsSize + actSize, batch);
  m_criticInput.topRows(obsSize) = observations;
  m_criticInput.bottomRows(actSize) = actions;

  // Both critics, then the per-sample minimum and the loss.
  const Eigen::MatrixXf& value1 = q1.forward(m_criticInput);
  const Eigen::MatrixXf& value2 = q2.forward(m_criticInput);
  m_gradQ1.resize(1, batch);
  m_gradQ2.resize(1, batch);
  const Eigen::RowVectorXf& logProb = policy.logProb();
  double loss = 0.0;
  for (Eigen::Index i = 0; i < batch; ++i) {
    const bool firstIsMin = value1(0, i) <= value2(0, i);
    const float minQ = firstIsMin ? value1(0, i) : value2(0, i);
    m_gradQ1(0, i) = firstIsMin ? -invBatch : 0.0f;
    m_gradQ2(0, i) = firstIsMin ? 0.0f : -invBatch;
    loss += static_cast<double>(alpha * logProb[i] - minQ);
  }

  // ∂J/∂a from the action rows of each critic's input gradient.
  m_gradActions = q1.backward(m_gradQ1).bottomRows(actSize);
  m_gradActions.noalias() += q2.backward(m_gradQ2).bottomRows(actSize);

  // Through the distribution to the actor's outputs.
  m_gradLogProb.setConstant(batch, alpha * invBatch);
  policy.backward(m_gradActions, m_gradLogProb, gradActorOutput);
  return static_cast<float>(loss / static_cast<double>(batch));
}

}  // namespace dojo::rl
