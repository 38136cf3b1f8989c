#pragma once
// A synthetic cartpole-like episode for the replay player tests: a track, a cart sliding along x
// and a swinging pole; terms "alive" (1 per step, weight 1) and "center" (|x|, weight −0.5).

#include <cmath>

#include "core/train/replay_file.h"

namespace dojo::widgets_test {

inline core::ReplayEpisode cartpoleLikeEpisode(int steps = 120) {
  using Shape = core::BodyVisual::Shape;
  core::ReplayEpisode e;
  core::ReplayHeader& h = e.header;
  h.sceneId = "cartpole";
  h.algorithmId = "ppo";
  h.runId = "cartpole_ppo_test";
  h.episode = 42;
  h.runStep = 5000;
  h.reasons = "best";
  h.timeStepSeconds = 0.02;
  h.render.bodies = {{.name = "track",
                      .shape = Shape::Box,
                      .size = Eigen::Vector3f(5.0f, 0.1f, 0.04f),
                      .color = Eigen::Vector4f(0.15f, 0.15f, 0.15f, 1.0f)},
                     {.name = "cart",
                      .shape = Shape::Box,
                      .size = Eigen::Vector3f(0.5f, 0.3f, 0.25f),
                      .color = Eigen::Vector4f(0.2f, 0.25f, 0.35f, 1.0f)},
                     {.name = "pole",
                      .shape = Shape::Capsule,
                      .size = Eigen::Vector3f(0.04f, 1.0f, 0.0f),
                      .color = Eigen::Vector4f(0.79f, 0.6f, 0.4f, 1.0f)}};
  h.render.cameraTarget = Eigen::Vector3f(0.0f, 0.0f, 0.5f);
  h.render.cameraDistance = 4.0f;
  h.terms = {{"alive", "Alive", 1.0}, {"center", "Center", -0.5}};
  e.poses.setZero(3 * core::kReplayPoseFloats, steps);
  e.observations.setZero(4, steps);
  e.actions.setZero(1, steps);
  e.rewards.setZero(steps);
  e.termValues.setZero(2, steps);
  core::PoseSnapshot snapshot;
  snapshot.poses.resize(3);
  double total = 0.0;
  for (int t = 0; t < steps; ++t) {
    const float x = 0.8f * std::sin(0.05f * static_cast<float>(t));
    const float theta = 0.3f * std::sin(0.11f * static_cast<float>(t));
    snapshot.poses[0].position = Eigen::Vector3f(0.0f, 0.0f, -0.02f);
    snapshot.poses[1].position = Eigen::Vector3f(x, 0.0f, 0.125f);
    snapshot.poses[2].position = Eigen::Vector3f(x + 0.5f * std::sin(theta), 0.0f, 0.25f + 0.5f * std::cos(theta));
    snapshot.poses[2].orientation = Eigen::Quaternionf(Eigen::AngleAxisf(theta, Eigen::Vector3f::UnitY()));
    e.setPoses(t, snapshot);
    e.observations.col(t) << x, 0.0f, theta, 0.0f;
    e.actions(0, t) = static_cast<float>(t % 2);
    e.termValues(0, t) = 1.0;
    e.termValues(1, t) = std::abs(x);
    const double reward = 1.0 * e.termValues(0, t) + -0.5 * e.termValues(1, t);
    e.rewards[t] = static_cast<float>(reward);
    total += reward;
  }
  h.recordedReturn = total;
  return e;
}

}  // namespace dojo::widgets_test
