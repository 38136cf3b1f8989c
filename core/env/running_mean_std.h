#pragma once
// Running mean and variance of a stream of vectors, merged batch by batch (SB3's RunningMeanStd).

#include <Eigen/Core>

namespace dojo::core {

class BinaryReader;
class BinaryWriter;

/// Per-element mean and population variance of every sample seen so far. Starts at mean 0,
/// variance 1 and a pseudo-count `epsilon`, and merges each batch with Chan et al.'s parallel
/// formula, exactly as Stable-Baselines3 does. Updating allocates nothing once sized.
class RunningMeanStd {
 public:
  /// Statistics of `dim` ≥ 1 elements; `epsilon` > 0 is the initial pseudo-count (SB3: 1e-4).
  explicit RunningMeanStd(int dim = 1, double epsilon = 1e-4);

  /// Adds a batch of samples, one per column (dim × n, n ≥ 1).
  void update(const Eigen::Ref<const Eigen::MatrixXf>& samples);
  /// Adds a batch of samples, one per column (dim × n, n ≥ 1).
  void update(const Eigen::Ref<const Eigen::MatrixXd>& samples);
  /// Merges a batch summarized by its mean, population variance and count (> 0).
  void updateFromMoments(const Eigen::VectorXd& batchMean, const Eigen::VectorXd& batchVar, double batchCount);

  /// Number of elements per sample.
  int dim() const { return static_cast<int>(m_mean.size()); }
  /// Per-element mean.
  const Eigen::VectorXd& mean() const { return m_mean; }
  /// Per-element population variance.
  const Eigen::VectorXd& var() const { return m_var; }
  /// Samples seen plus the initial pseudo-count.
  double count() const { return m_count; }
  /// Replaces the statistics (sizes must equal dim(), count > 0), e.g. to sync an evaluation copy.
  void set(const Eigen::VectorXd& mean, const Eigen::VectorXd& var, double count);

  /// Writes mean, variance and count.
  void save(BinaryWriter& out) const;
  /// Reads save(); throws InputError when the data is malformed or has another dimension.
  void load(BinaryReader& in);

 private:
  template <class Matrix>
  void updateFrom(const Matrix& samples);

  Eigen::VectorXd m_mean;
  Eigen::VectorXd m_var;
  double m_count;
  // Scratch for the batch moments.
  Eigen::VectorXd m_batchMean;
  Eigen::VectorXd m_batchVar;
};

}  // namespace dojo::core
