#pragma once
// Camera frames as pictures: depth through a colour map (with the map itself for a legend), RGB as
// is, the mask with one distinct colour per drawable.

#include <QColor>
#include <QImage>

#include "core/base/camera_frame.h"

namespace dojo::widgets {

/// The depth colour map at t ∈ [0, 1] (near → far): viridis-like, dark violet through teal to yellow.
QColor depthColor(double t);
/// The colour of drawable `index` in a mask (≥ 0; golden-angle hues so neighbours differ); black for −1.
QColor maskColor(int index);

/// The depth image: metres mapped linearly from near (t = 0) to far (t = 1); pixels at or beyond
/// far (nothing seen) black. Null when the frame has no depth.
QImage depthImage(const core::CameraFrame& frame);
/// The RGB image; null when the frame has none.
QImage rgbImage(const core::CameraFrame& frame);
/// The mask image (maskColor per pixel); null when the frame has none.
QImage maskImage(const core::CameraFrame& frame);
/// A horizontal strip of the depth colour map, `width` × `height`, near on the left.
QImage depthLegend(int width, int height);

}  // namespace dojo::widgets
