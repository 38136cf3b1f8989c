// World::findInstability: the scene-independent physics blow-up check.
//
// 1. Rigid bodies (dynamic ones; static bodies cannot move): centre-of-mass distance from the
//    origin, linear and angular speed, in body order.
// 2. Robots: the base's position, linear and angular speed, then every link's world position and
//    every joint's speed (rad/s, m/s for prismatic joints), in robot and link order.
// 3. A NaN fails every comparison, so each test is written as "not within the bound": a NaN or an
//    infinity counts as beyond it.
#include <cmath>
#include <cstdio>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <btBulletDynamicsCommon.h>

#include "core/sim/world.h"

namespace dojo::sim {
namespace {

// True (and the reason written) when `value` is not within [0, bound].
bool beyond(double value, double bound, const std::string& what, const char* quantity, const char* unit,
            std::string& reason) {
  if (value <= bound) return false;
  char text[160];
  std::snprintf(text, sizeof text, " %s %.3g %s > %.6g", quantity, value, unit, bound);
  reason = what + text;
  return true;
}

double length(const btVector3& v) {
  return std::sqrt(static_cast<double>(v.x()) * v.x() + static_cast<double>(v.y()) * v.y() +
                   static_cast<double>(v.z()) * v.z());
}

}  // namespace

bool World::findInstability(const StabilityBounds& bounds, std::string& reason) const {
  // Dynamic rigid bodies.
  for (const Body& body : m_bodies) {
    if (body.spec.mass <= 0.0f) continue;
    const btRigidBody& rigid = *body.body;
    const double distance = length(rigid.getWorldTransform().getOrigin());
    const double speed = length(rigid.getLinearVelocity());
    const double spin = length(rigid.getAngularVelocity());
    if (!(distance <= bounds.maxPosition) || !(speed <= bounds.maxSpeed) || !(spin <= bounds.maxAngularSpeed)) {
      const std::string what = "body '" + body.spec.name + "'";
      return beyond(distance, bounds.maxPosition, what, "distance", "m", reason) ||
             beyond(speed, bounds.maxSpeed, what, "speed", "m/s", reason) ||
             beyond(spin, bounds.maxAngularSpeed, what, "angular speed", "rad/s", reason);
    }
  }

  // Robots: base, then links and joints.
  for (const auto& robot : m_robots) {
    const btMultiBody& multiBody = robot->multiBody();
    const std::string& name = robot->spec().name;
    const double baseDistance = length(multiBody.getBaseWorldTransform().getOrigin());
    const double baseSpeed = length(multiBody.getBaseVel());
    const double baseSpin = length(multiBody.getBaseOmega());
    if (!(baseDistance <= bounds.maxPosition) || !(baseSpeed <= bounds.maxSpeed) ||
        !(baseSpin <= bounds.maxAngularSpeed)) {
      const std::string what = "robot '" + name + "' base";
      return beyond(baseDistance, bounds.maxPosition, what, "distance", "m", reason) ||
             beyond(baseSpeed, bounds.maxSpeed, what, "speed", "m/s", reason) ||
             beyond(baseSpin, bounds.maxAngularSpeed, what, "angular speed", "rad/s", reason);
    }
    for (int link = 0; link < multiBody.getNumLinks(); ++link) {
      const double distance = length(multiBody.getLink(link).m_cachedWorldTransform.getOrigin());
      const bool moves = multiBody.getLink(link).m_dofCount > 0;
      const double jointSpeed = moves ? std::abs(static_cast<double>(multiBody.getJointVel(link))) : 0.0;
      if (!(distance <= bounds.maxPosition) || !(jointSpeed <= bounds.maxAngularSpeed)) {
        const std::string what =
            "robot '" + name + "' link '" + robot->spec().links[static_cast<std::size_t>(link)].name + "'";
        return beyond(distance, bounds.maxPosition, what, "distance", "m", reason) ||
               beyond(jointSpeed, bounds.maxAngularSpeed, what, "joint speed", "rad/s", reason);
      }
    }
  }
  return false;
}

}  // namespace dojo::sim
