// Object sets of the grasping scene as bodies (random objects and wooden blocks).
#include "core/sim/grasp_objects.h"

#include <stdexcept>

namespace dojo::sim {

int graspObjectCount(GraspObjectSet set) {
  return set == GraspObjectSet::Random ? kRandomObjectCount : kWoodenBlockCount;
}

BodySpec randomObjectBody(const RandomObject& object, const std::string& name) {
  BodySpec body;
  body.name = name;
  body.shape = object.shape;
  body.mass = object.mass;
  body.material.friction = 1.0f;
  body.material.restitution = 0.0f;
  body.color = object.color;
  return body;
}

BodySpec graspObjectBody(GraspObjectSet set, int id, const std::string& name) {
  if (id < 0 || id >= graspObjectCount(set)) throw std::out_of_range("grasp object id " + std::to_string(id));
  if (set == GraspObjectSet::Blocks) return woodenBlockBody(static_cast<WoodenBlock>(id), name);
  return randomObjectBody(generateRandomObject(id), name);
}

}  // namespace dojo::sim
