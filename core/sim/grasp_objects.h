#pragma once
// The grasping scene's object sets as bodies: procedural objects by id (random_object.h) or the
// wooden blocks (wooden_blocks.h). A viewer previews an object with graspObjectBody(set, id).

#include <string>

#include "core/sim/random_object.h"
#include "core/sim/wooden_blocks.h"
#include "core/sim/world.h"

namespace dojo::sim {

/// Where the objects of an episode come from.
enum class GraspObjectSet { Random, Blocks };

/// Number of ids in a set (1000 random objects, 6 blocks).
int graspObjectCount(GraspObjectSet set);

/// A random object as a dynamic body: its compound, mass, colour, friction 1.0, restitution 0.
BodySpec randomObjectBody(const RandomObject& object, const std::string& name);

/// Object `id` of `set` as a body at the origin (random: 0–999, blocks: 0–5 in the table's order);
/// std::out_of_range for another id.
BodySpec graspObjectBody(GraspObjectSet set, int id, const std::string& name);

}  // namespace dojo::sim
