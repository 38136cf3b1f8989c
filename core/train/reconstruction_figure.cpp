// The figure is drawn into a byte raster row by row; gaps are mid-grey so black and white images
// stay distinguishable from the background.
#include "core/train/reconstruction_figure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dojo::core {

std::string reconstructionFigurePgm(const Eigen::MatrixXf& inputs, const Eigen::MatrixXf& outputs, int width,
                                    int height, int zoom) {
  if (inputs.rows() != static_cast<Eigen::Index>(width) * height || outputs.rows() != inputs.rows() ||
      outputs.cols() != inputs.cols() || inputs.cols() == 0 || zoom < 1)
    throw std::invalid_argument("reconstructionFigurePgm: inputs and outputs must be non-empty and of one size");
  constexpr int gap = 2;
  const int tileW = width * zoom, tileH = height * zoom;
  const int figureW = 2 * tileW + 3 * gap;
  const int pairs = static_cast<int>(inputs.cols());
  const int figureH = pairs * (tileH + gap) + gap;
  std::string raster(static_cast<std::size_t>(figureW) * figureH, static_cast<char>(128));

  // One tile: values mapped by the pair's range, each pixel a zoom × zoom block.
  auto drawTile = [&](const Eigen::VectorXf& values, float low, float high, int left, int top) {
    const float range = high > low ? high - low : 1.0f;
    for (int y = 0; y < tileH; ++y)
      for (int x = 0; x < tileW; ++x) {
        const float v = std::clamp((values[(y / zoom) * width + x / zoom] - low) / range, 0.0f, 1.0f);
        raster[static_cast<std::size_t>(top + y) * figureW + left + x] = static_cast<char>(std::lround(v * 255.0f));
      }
  };
  for (int i = 0; i < pairs; ++i) {
    const Eigen::VectorXf input = inputs.col(i), output = outputs.col(i);
    const int top = gap + i * (tileH + gap);
    drawTile(input, input.minCoeff(), input.maxCoeff(), gap, top);
    drawTile(output, input.minCoeff(), input.maxCoeff(), 2 * gap + tileW, top);
  }
  return "P5\n" + std::to_string(figureW) + " " + std::to_string(figureH) + "\n255\n" + raster;
}

}  // namespace dojo::core
