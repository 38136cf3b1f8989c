// Running mean/variance with Chan, Golub & LeVeque's parallel merge ("Updating Formulae and a
// Pairwise Algorithm for Computing Sample Variances", 1979), as in Stable-Baselines3.
//
// 1. State: mean, population variance, count; initially 0, 1 and a small pseudo-count ε.
// 2. A batch contributes its own mean and population variance (two passes, like numpy.var).
// 3. Merge: δ = mean_b − mean, n = count + n_b, mean += δ·n_b/n,
//    var = (var·count + var_b·n_b + δ²·count·n_b/n) / n, count = n.
#include "core/env/running_mean_std.h"

#include <cmath>
#include <stdexcept>

#include "core/base/binary_io.h"

namespace dojo::core {

RunningMeanStd::RunningMeanStd(int dim, double epsilon)
    : m_mean(Eigen::VectorXd::Zero(dim)),
      m_var(Eigen::VectorXd::Ones(dim)),
      m_count(epsilon),
      m_batchMean(dim),
      m_batchVar(dim) {
  if (dim < 1) throw std::invalid_argument("RunningMeanStd needs dim >= 1");
  if (!(epsilon > 0.0)) throw std::invalid_argument("RunningMeanStd needs epsilon > 0");
}

template <class Matrix>
void RunningMeanStd::updateFrom(const Matrix& samples) {
  if (samples.rows() != m_mean.size() || samples.cols() < 1)
    throw std::invalid_argument("RunningMeanStd::update: wrong sample shape");
  const double n = static_cast<double>(samples.cols());
  // Batch mean, then the mean squared deviation from it.
  m_batchMean.setZero();
  for (Eigen::Index j = 0; j < samples.cols(); ++j) m_batchMean += samples.col(j).template cast<double>();
  m_batchMean /= n;
  m_batchVar.setZero();
  for (Eigen::Index j = 0; j < samples.cols(); ++j)
    m_batchVar += (samples.col(j).template cast<double>() - m_batchMean).array().square().matrix();
  m_batchVar /= n;
  updateFromMoments(m_batchMean, m_batchVar, n);
}

void RunningMeanStd::update(const Eigen::Ref<const Eigen::MatrixXf>& samples) { updateFrom(samples); }
void RunningMeanStd::update(const Eigen::Ref<const Eigen::MatrixXd>& samples) { updateFrom(samples); }

void RunningMeanStd::updateFromMoments(const Eigen::VectorXd& batchMean, const Eigen::VectorXd& batchVar,
                                       double batchCount) {
  // Chan's merge of (mean, var, count) with the batch's moments, element-wise.
  const double total = m_count + batchCount;
  for (Eigen::Index k = 0; k < m_mean.size(); ++k) {
    const double delta = batchMean[k] - m_mean[k];
    const double m2 = m_var[k] * m_count + batchVar[k] * batchCount + delta * delta * m_count * batchCount / total;
    m_mean[k] += delta * batchCount / total;
    m_var[k] = m2 / total;
  }
  m_count = total;
}

void RunningMeanStd::set(const Eigen::VectorXd& mean, const Eigen::VectorXd& var, double count) {
  if (mean.size() != m_mean.size() || var.size() != m_var.size() || !(count > 0.0))
    throw std::invalid_argument("RunningMeanStd::set: wrong sizes or count");
  m_mean = mean;
  m_var = var;
  m_count = count;
}

void RunningMeanStd::save(BinaryWriter& out) const {
  out.writeMatrix(m_mean);
  out.writeMatrix(m_var);
  out.write<double>(m_count);
}

void RunningMeanStd::load(BinaryReader& in) {
  auto mean = in.readMatrix<Eigen::VectorXd>(m_mean.size(), 1);
  auto var = in.readMatrix<Eigen::VectorXd>(m_var.size(), 1);
  const auto count = in.read<double>();
  if (!(count > 0.0) || !std::isfinite(count) || !mean.allFinite() || !var.allFinite() || (var.array() < 0.0).any())
    in.corrupt("running statistics");
  m_mean = std::move(mean);
  m_var = std::move(var);
  m_count = count;
}

}  // namespace dojo::core
