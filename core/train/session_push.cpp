// Session pushes: the studio's Ctrl+drag perturbation (MuJoCo's), as a spring on one drawable.
//
// 1. Callers set or clear the requested spring under the mutex and raise a flag; the worker looks
//    at the flag before every step (an atomic load, so a session without pushes pays nothing else).
// 2. While a push is active the worker reads agent 0's poses, puts the grabbed point in the world,
//    computes the capped spring force and hands it to the env (Env::applyPush) for that step.
// 3. When it ends (or the run does) one "push" event goes to events.jsonl: the body's name and
//    index, the start step, the duration in env steps and wall seconds, the peak force and the
//    mean force vector (N), the spring's stiffness, whether the scene could apply it, and the
//    grabbed point (body frame) and the last target (world), so a replay can draw the spring.
#include <cmath>

#include "core/train/json_text.h"
#include "core/train/session.h"

namespace dojo::core {

void Session::setPush(const PushSpring& spring) {
  std::lock_guard lock(m_mutex);
  m_requestedPush = spring;
  m_pushChanged.store(true, std::memory_order_release);
}

void Session::endPush() {
  std::lock_guard lock(m_mutex);
  m_requestedPush.reset();
  m_pushChanged.store(true, std::memory_order_release);
}

void Session::applyPush() {
  // Take the caller's latest request: start, move or end the push.
  if (m_pushChanged.exchange(false, std::memory_order_acq_rel)) {
    std::optional<PushSpring> requested;
    {
      std::lock_guard lock(m_mutex);
      requested = m_requestedPush;
    }
    if (!requested) {
      if (m_push) finishPush();
    } else if (m_push && m_push->spring.body == requested->body) {
      m_push->spring = *requested;
    } else {
      if (m_push) finishPush();
      const RenderDescription render = m_env->renderDescription();
      const auto index = static_cast<std::size_t>(requested->body);
      if (requested->body < 0 || index >= render.bodies.size()) return;
      m_push = ActivePush{
          .spring = *requested, .bodyName = render.bodies[index].name, .startStep = m_steps, .startWall = wallTime()};
    }
  }
  if (!m_push) return;

  // The spring's force from the drawable's pose now, for this step.
  m_env->poses(m_pushPoses);
  const auto index = static_cast<std::size_t>(m_push->spring.body);
  if (index >= m_pushPoses.poses.size()) return;
  const Pose& pose = m_pushPoses.poses[index];
  const Eigen::Vector3f anchor = pose.position + pose.orientation * m_push->spring.localAnchor;
  const Eigen::Vector3f force = springForce(m_push->spring, anchor);
  m_push->applied = m_env->applyPush({.body = m_push->spring.body, .point = anchor, .force = force}) || m_push->applied;
  ++m_push->steps;
  m_push->peakForce = std::max(m_push->peakForce, static_cast<double>(force.norm()));
  m_push->forceSum += force.cast<double>();
}

void Session::finishPush() {
  // One event per push, written when it ends.
  const ActivePush push = *m_push;
  m_push.reset();
  const Eigen::Vector3d mean =
      push.steps > 0 ? Eigen::Vector3d(push.forceSum / static_cast<double>(push.steps)) : Eigen::Vector3d::Zero();
  emitEvent("push", [&](JsonObject& o) {
    o.string("body", push.bodyName).integer("body_index", push.spring.body);
    o.integer("start", push.startStep).integer("duration_steps", push.steps);
    o.number("duration", std::round((wallTime() - push.startWall) * 1000.0) / 1000.0);
    o.number("force", push.peakForce);
    o.raw("mean_force", "[" + jsonNumber(mean.x()) + "," + jsonNumber(mean.y()) + "," + jsonNumber(mean.z()) + "]");
    o.number("stiffness", push.spring.stiffness).boolean("applied", push.applied);
    const Eigen::Vector3f& a = push.spring.localAnchor;
    const Eigen::Vector3f& t = push.spring.target;
    o.raw("local_anchor", "[" + jsonNumber(a.x()) + "," + jsonNumber(a.y()) + "," + jsonNumber(a.z()) + "]");
    o.raw("target", "[" + jsonNumber(t.x()) + "," + jsonNumber(t.y()) + "," + jsonNumber(t.z()) + "]");
  });
}

}  // namespace dojo::core
