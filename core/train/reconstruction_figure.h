#pragma once
// The autoencoder's reconstruction figure as a plain grey image file (binary PGM, no image library):
// each row one input beside its reconstruction.

#include <string>

#include <Eigen/Core>

namespace dojo::core {

/// A binary PGM ("P5") of rows [input | reconstruction] for every column of `inputs` / `outputs`
/// (width × height values each, row-major), each pixel drawn `zoom` × `zoom`, a 2-pixel gap between
/// the two and between rows. Each pair shares one grey range: the input's min → black, max → white.
std::string reconstructionFigurePgm(const Eigen::MatrixXf& inputs, const Eigen::MatrixXf& outputs, int width,
                                    int height, int zoom = 3);

}  // namespace dojo::core
