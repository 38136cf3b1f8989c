#pragma once
// The six wooden test blocks of the grasping seed (gripper-spec §1.4: Breyer's cube, two cuboids,
// cylinder, triangle prism and circular segment), rebuilt from their dimensions and masses.

#include <array>
#include <string>

#include "core/sim/world.h"

namespace dojo::sim {

/// The blocks, in the order of the spec's table.
enum class WoodenBlock { Cube = 0, Cuboid0, Cuboid1, Cylinder, TrianglePrism, CircularSegment };

/// Number of wooden blocks.
inline constexpr int kWoodenBlockCount = 6;

/// "cube", "cuboid0", "cuboid1", "cylinder", "triangle_prism", "circular_segment".
const char* woodenBlockName(WoodenBlock block);

/// The block as a dynamic body named `name` (pose at the origin): its shape centred on its centroid,
/// the table's mass, friction 1.0 (the cylinder with rolling friction 0.004), a wood colour.
/// Sizes: cube 0.03³; cuboid0 0.03 × 0.06 × 0.03; cuboid1 0.015 × 0.09 × 0.03; cylinder Ø 0.03 ×
/// 0.06 (axis along z); triangle prism an equilateral triangle of side 0.04 in x–z, 0.03 long in y;
/// circular segment a 0.05 chord (y) and 0.02 rise (z), 0.03 thick (x).
BodySpec woodenBlockBody(WoodenBlock block, const std::string& name);

}  // namespace dojo::sim
