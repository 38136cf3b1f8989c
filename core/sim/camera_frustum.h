#pragma once
// The drawable of a camera's view: a translucent pyramid from the camera's origin to its image
// rectangle at a chosen depth, for editors and viewports (a core::BodyVisual mesh).

#include <string>

#include "core/base/render_description.h"
#include "core/sim/camera_config.h"

namespace dojo::sim {

/// The camera's frustum as a closed mesh in the camera frame (apex at the origin, base the image's
/// corners at z-depth `depth` m, > 0), coloured `color`, named `name`; draw it at the camera's pose.
core::BodyVisual cameraFrustumVisual(const CameraConfig& config, float depth, const std::string& name,
                                     const Eigen::Vector4f& color = Eigen::Vector4f(0.95f, 0.85f, 0.2f, 0.35f));

}  // namespace dojo::sim
