#pragma once
// BodyPicker: which body a ray hits first, by ray vs. shape tests in each body's frame.

#include <limits>

#include "core/base/render_description.h"
#include "widgets/viewport/ray.h"

namespace dojo::widgets {

class SceneDrawList;

/// Ray casts against the bodies of a scene. Boxes, spheres, cylinders, capsules and planes are
/// tested exactly; meshes triangle by triangle. Plain math, testable without OpenGL.
class BodyPicker {
 public:
  /// Returned when a ray misses.
  static constexpr float kMiss = std::numeric_limits<float>::infinity();

  /// Distance along the ray (in units of its direction's length) to the first hit of the body at
  /// `pose`, or kMiss. Rays starting inside a shape hit its far side.
  static float hitDistance(const core::BodyVisual& body, const core::Pose& pose, const Ray& ray);
  /// The index of the nearest body hit by the ray, or −1 when none is.
  static int pick(const SceneDrawList& scene, const Ray& ray);
};

}  // namespace dojo::widgets
