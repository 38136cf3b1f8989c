#pragma once
// ReconstructionView: images beside their autoencoder reconstructions, one pair per row.

#include <QString>
#include <QWidget>

#include <vector>

#include <Eigen/Core>

namespace dojo::widgets {

/// One image and its reconstruction, both height × width values, row-major, row 0 at the top.
struct ImagePair {
  int width = 0;
  int height = 0;
  Eigen::VectorXf input;
  Eigen::VectorXf output;
  /// Shown under the pair (e.g. "test 3, MSE 0.0012").
  QString caption;
};

/// Draws each pair as two grey images side by side (nearest-neighbour scaled, a shared grey range
/// per pair: the input's min → black, max → white, so both sides are comparable), with column
/// titles "input" and "reconstruction" and the caption under each row. Pairs flow into as many
/// columns as fit.
class ReconstructionView : public QWidget {
  Q_OBJECT

 public:
  explicit ReconstructionView(QWidget* parent = nullptr);

  /// Replaces the pairs shown.
  void setPairs(std::vector<ImagePair> pairs);
  const std::vector<ImagePair>& pairs() const { return m_pairs; }
  /// Text shown when there are no pairs.
  void setPlaceholder(const QString& text);

  QSize sizeHint() const override { return {560, 420}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<ImagePair> m_pairs;
  QString m_placeholder;
};

/// A grey QImage of `values` (width × height, row-major) mapping [low, high] to [0, 255].
QImage greyImage(const Eigen::VectorXf& values, int width, int height, float low, float high);

}  // namespace dojo::widgets
