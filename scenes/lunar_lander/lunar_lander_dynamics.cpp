// LunarLander's step arithmetic, operation for operation as gymnasium/envs/box2d/lunar_lander.py
// writes it in Python floats (the scenes library is built with -ffp-contract=off, so nothing fuses).
#include "scenes/lunar_lander/lunar_lander_dynamics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dojo::scenes::lunar {

StateVector stateVector(const LanderBodyState& l, bool leg0Contact, bool leg1Contact) {
  // The pad height is H/4 here although the smoothed pad surface is at 3.3 m.
  const double helipadY = kH / 4;
  return {(l.x - kW / 2) / (kW / 2),
          (l.y - (helipadY + kLegDown / kScale)) / (kH / 2),
          l.vx * (kW / 2) / kFps,
          l.vy * (kH / 2) / kFps,
          l.angle,
          20.0 * l.angularVelocity / kFps,
          leg0Contact ? 1.0 : 0.0,
          leg1Contact ? 1.0 : 0.0};
}

std::array<double, kChunks> smoothTerrain(std::array<double, kChunks + 1> height) {
  for (int i = kChunks / 2 - 2; i <= kChunks / 2 + 2; ++i) height[static_cast<std::size_t>(i)] = kH / 4;
  std::array<double, kChunks> smooth{};
  for (int i = 0; i < kChunks; ++i) {
    const double before = height[static_cast<std::size_t>(i == 0 ? kChunks : i - 1)];
    smooth[static_cast<std::size_t>(i)] =
        kTerrainSmoothing * (before + height[static_cast<std::size_t>(i)] + height[static_cast<std::size_t>(i + 1)]);
  }
  return smooth;
}

double shaping(const StateVector& s) {
  return -100 * std::sqrt(s[0] * s[0] + s[1] * s[1]) - 100 * std::sqrt(s[2] * s[2] + s[3] * s[3]) -
         100 * std::abs(s[4]) + 10 * s[6] + 10 * s[7];
}

EngineImpulse mainEngineImpulse(double x, double y, double angle, const std::array<double, 2>& d, double power) {
  const double tip[2] = {std::sin(angle), std::cos(angle)};
  const double side[2] = {-tip[1], tip[0]};
  const double ox = tip[0] * (kMainEngineYLocation / kScale + 2 * d[0]) + side[0] * d[1];
  const double oy = -tip[1] * (kMainEngineYLocation / kScale + 2 * d[0]) - side[1] * d[1];
  return {.ix = -ox * kMainEnginePower * power, .iy = -oy * kMainEnginePower * power, .px = x + ox, .py = y + oy};
}

EngineImpulse sideEngineImpulse(double x, double y, double angle, const std::array<double, 2>& d, double direction,
                                double power) {
  const double tip[2] = {std::sin(angle), std::cos(angle)};
  const double side[2] = {-tip[1], tip[0]};
  const double ox = tip[0] * d[0] + side[0] * (3 * d[1] + direction * kSideEngineAway / kScale);
  const double oy = -tip[1] * d[0] - side[1] * (3 * d[1] + direction * kSideEngineAway / kScale);
  return {.ix = -ox * kSideEnginePower * power,
          .iy = -oy * kSideEnginePower * power,
          .px = x + ox - tip[0] * 17 / kScale,
          .py = y + oy + tip[1] * kSideEngineHeight / kScale};
}

double windShape(double k) { return std::tanh(std::sin(0.02 * k) + std::sin(std::numbers::pi * 0.01 * k)); }

Throttle discreteThrottle(int action) {
  Throttle t;
  if (action == 2) t.main = 1.0;
  if (action == 1 || action == 3) {
    t.side = 1.0;
    t.sideDirection = action - 2;
  }
  return t;
}

Throttle continuousThrottle(double a0, double a1) {
  a0 = std::clamp(a0, -1.0, 1.0);
  a1 = std::clamp(a1, -1.0, 1.0);
  Throttle t;
  if (a0 > 0.0) t.main = (std::clamp(a0, 0.0, 1.0) + 1.0) * 0.5;
  if (std::abs(a1) > 0.5) {
    t.sideDirection = a1 > 0.0 ? 1.0 : -1.0;
    t.side = std::clamp(std::abs(a1), 0.5, 1.0);
  }
  return t;
}

}  // namespace dojo::scenes::lunar
