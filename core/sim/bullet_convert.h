#pragma once
// Conversions between Eigen/core poses and Bullet's types (internal to core/sim and benchmarks).

#include <btBulletDynamicsCommon.h>

#include "core/sim/shapes.h"

namespace dojo::sim::detail {

/// Eigen vector to Bullet.
inline btVector3 toBt(const Eigen::Vector3f& v) { return btVector3(v.x(), v.y(), v.z()); }
/// Bullet vector to Eigen.
inline Eigen::Vector3f fromBt(const btVector3& v) { return Eigen::Vector3f(v.x(), v.y(), v.z()); }
/// Eigen quaternion to Bullet.
inline btQuaternion toBt(const Eigen::Quaternionf& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
/// Bullet quaternion to Eigen.
inline Eigen::Quaternionf fromBt(const btQuaternion& q) { return Eigen::Quaternionf(q.w(), q.x(), q.y(), q.z()); }
/// Pose to Bullet transform.
inline btTransform toBt(const Pose& pose) {
  return btTransform(toBt(pose.orientation.normalized()), toBt(pose.position));
}
/// Bullet transform to pose.
inline Pose fromBt(const btTransform& t) {
  Pose pose;
  pose.position = fromBt(t.getOrigin());
  pose.orientation = fromBt(t.getRotation()).normalized();
  return pose;
}

}  // namespace dojo::sim::detail
