// What the viewport and replays draw of LunarLander: Box2D's (x, y) becomes (x − 10, 0, y), so the
// pad is centred on the origin with z up, and a counter-clockwise Box2D angle α is a turn of −α
// about +y. Poses carry everything that changes: the terrain (new every episode), the lander,
// the legs and the flames.
//
// 1. Terrain: per segment between two smoothed heights, five vertical columns topped by a thin crust
//    slab turned to the segment's slope, over one base slab (a pose has no scale, so the terrain is
//    built from fixed-size pieces that move).
// 2. Pad flags at x = 8 and 12 m, from H/4 up 50 px.
// 3. Hull (an extruded mesh of Gymnasium's polygon), the two legs (boxes).
// 4. Flames: capsules hidden inside the hull that slide out by the last step's throttle, the main
//    one below, a side one on the side its exhaust leaves (the +x side for discrete action 1).
#include <cmath>
#include <numbers>

#include "scenes/lunar_lander/lunar_lander_env.h"

namespace dojo::scenes {
namespace {
using namespace lunar;

constexpr int kSegments = kChunks - 1;
constexpr int kColumnsPerSegment = 5;
constexpr int kColumns = kSegments * kColumnsPerSegment;
constexpr float kColumnWidth = 0.4f, kColumnHeight = 7.0f, kCrustWidth = 0.65f, kCrustThickness = 0.3f;
constexpr float kTerrainDepth = 2.0f, kBaseTop = -0.4f, kBaseBottom = -7.5f;
constexpr float kLanderDepth = 0.6f, kLegDepth = 0.3f;
constexpr float kMainFlameRadius = 0.07f, kMainFlameLength = 0.45f;
constexpr float kSideFlameRadius = 0.05f, kSideFlameLength = 0.2f;
constexpr float kSideFlameHeight = 0.35f;  // above the hull's centre, m
// Body indices.
constexpr int kBase = 0, kFirstColumn = 1, kFirstCrust = kFirstColumn + kColumns, kFlags = kFirstCrust + kColumns;
constexpr int kHull = kFlags + 4, kLegs = kHull + 1, kMainFlame = kLegs + 2, kSideFlames = kMainFlame + 1;
constexpr int kBodyCount = kSideFlames + 2;

const Eigen::Vector4f kMoonColor(0.82f, 0.82f, 0.84f, 1.0f);
const Eigen::Vector4f kHullColor(0.5f, 0.4f, 0.9f, 1.0f);
const Eigen::Vector4f kLegColor(0.3f, 0.24f, 0.6f, 1.0f);
const Eigen::Vector4f kFlameColor(1.0f, 0.55f, 0.1f, 1.0f);
const Eigen::Vector4f kFlagColor(0.8f, 0.8f, 0.0f, 1.0f);

// A turn by a Box2D angle, seen in the x–z plane.
Eigen::Quaternionf turn(double angle) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(-static_cast<float>(angle), Eigen::Vector3f::UnitY()));
}
Eigen::Vector3f toWorld(double x, double y) { return {static_cast<float>(x - kW / 2), 0.0f, static_cast<float>(y)}; }

// The hull polygon extruded along y, with outward faces.
core::BodyVisual hullMesh() {
  core::BodyVisual hull{.name = "lander", .shape = core::BodyVisual::Shape::Mesh, .color = kHullColor};
  const int n = static_cast<int>(kLanderPoly.size());
  hull.meshVertices.resize(3, 2 * n);
  for (int k = 0; k < n; ++k) {
    const auto x = static_cast<float>(kLanderPoly[static_cast<std::size_t>(k)][0] / kScale);
    const auto z = static_cast<float>(kLanderPoly[static_cast<std::size_t>(k)][1] / kScale);
    hull.meshVertices.col(k) = Eigen::Vector3f(x, -kLanderDepth / 2, z);
    hull.meshVertices.col(n + k) = Eigen::Vector3f(x, kLanderDepth / 2, z);
  }
  hull.meshTriangles.resize(3, 2 * (n - 2) + 2 * n);
  int t = 0;
  for (int k = 1; k + 1 < n; ++k) {
    hull.meshTriangles.col(t++) = Eigen::Vector3i(0, k, k + 1);          // front (−y)
    hull.meshTriangles.col(t++) = Eigen::Vector3i(n, n + k + 1, n + k);  // back (+y)
  }
  for (int k = 0; k < n; ++k) {
    const int next = (k + 1) % n;
    hull.meshTriangles.col(t++) = Eigen::Vector3i(k, n + k, n + next);
    hull.meshTriangles.col(t++) = Eigen::Vector3i(k, n + next, next);
  }
  return hull;
}

core::BodyVisual box(std::string name, const Eigen::Vector3f& size, const Eigen::Vector4f& color) {
  return {.name = std::move(name), .shape = core::BodyVisual::Shape::Box, .size = size, .color = color};
}

}  // namespace

core::RenderDescription LunarLanderEnv::renderDescription() const {
  core::RenderDescription d;
  d.bodies.reserve(kBodyCount);
  d.bodies.push_back(box("moon", {static_cast<float>(kW), kTerrainDepth, kBaseTop - kBaseBottom}, kMoonColor));
  for (int c = 0; c < kColumns; ++c)
    d.bodies.push_back(
        box("terrain_column_" + std::to_string(c), {kColumnWidth, kTerrainDepth, kColumnHeight}, kMoonColor));
  for (int c = 0; c < kColumns; ++c)
    d.bodies.push_back(
        box("terrain_crust_" + std::to_string(c), {kCrustWidth, kTerrainDepth, kCrustThickness}, kMoonColor));
  const auto poleHeight = static_cast<float>(50 / kScale);
  for (const char* side : {"left", "right"}) {
    d.bodies.push_back(box(std::string("flag_pole_") + side, {0.04f, 0.04f, poleHeight}, {0.9f, 0.9f, 0.9f, 1.0f}));
    d.bodies.push_back(box(std::string("flag_") + side,
                           {static_cast<float>(25 / kScale), 0.02f, static_cast<float>(10 / kScale)}, kFlagColor));
  }
  d.bodies.push_back(hullMesh());
  const Eigen::Vector3f legSize(static_cast<float>(2 * kLegW / kScale), kLegDepth,
                                static_cast<float>(2 * kLegH / kScale));
  d.bodies.push_back(box("leg_right", legSize, kLegColor));  // legs[0], on the +x side
  d.bodies.push_back(box("leg_left", legSize, kLegColor));
  d.bodies.push_back({.name = "main_flame",
                      .shape = core::BodyVisual::Shape::Capsule,
                      .size = {kMainFlameRadius, kMainFlameLength, 0.0f},
                      .color = kFlameColor});
  for (const char* side : {"side_flame_right", "side_flame_left"})
    d.bodies.push_back({.name = side,
                        .shape = core::BodyVisual::Shape::Capsule,
                        .size = {kSideFlameRadius, kSideFlameLength, 0.0f},
                        .color = kFlameColor});
  // The whole 20 m × 13.3 m screen of Gymnasium's view.
  d.cameraTarget = Eigen::Vector3f(0.0f, 0.0f, 5.0f);
  d.cameraDistance = 21.0f;
  return d;
}

void LunarLanderEnv::poses(core::PoseSnapshot& out) const {
  out.poses.resize(kBodyCount);
  for (core::Pose& p : out.poses) p = core::Pose{};
  auto at = [&](int index) -> core::Pose& { return out.poses[static_cast<std::size_t>(index)]; };
  // 1. Terrain.
  at(kBase).position = Eigen::Vector3f(0.0f, 0.0f, 0.5f * (kBaseTop + kBaseBottom));
  const double segmentWidth = kW / kSegments;
  for (int s = 0; s < kSegments; ++s) {
    const double y1 = m_terrain[static_cast<std::size_t>(s)], y2 = m_terrain[static_cast<std::size_t>(s + 1)];
    const double slope = std::atan2(y2 - y1, segmentWidth);
    for (int j = 0; j < kColumnsPerSegment; ++j) {
      const int c = s * kColumnsPerSegment + j;
      const double u = (j + 0.5) / kColumnsPerSegment;
      const double x = segmentWidth * (s + u), y = y1 + (y2 - y1) * u;
      at(kFirstColumn + c).position = toWorld(x, y - 0.05 - 0.5 * kColumnHeight);
      at(kFirstCrust + c).position =
          toWorld(x + 0.5 * kCrustThickness * std::sin(slope), y - 0.5 * kCrustThickness * std::cos(slope));
      at(kFirstCrust + c).orientation = turn(slope);
    }
  }
  // 2. Flags.
  const double flagBottom = kH / 4, flagTop = flagBottom + 50 / kScale;
  // The pad's chunk indices, as Gymnasium's CHUNKS // 2 ∓ 1 (integer division on purpose).
  constexpr int kPadLeftChunk = kChunks / 2 - 1;
  constexpr int kPadRightChunk = kChunks / 2 + 1;
  const double flagX[2] = {kW / (kChunks - 1) * kPadLeftChunk, kW / (kChunks - 1) * kPadRightChunk};
  for (int f = 0; f < 2; ++f) {
    at(kFlags + 2 * f).position = toWorld(flagX[f], 0.5 * (flagBottom + flagTop));
    at(kFlags + 2 * f + 1).position = toWorld(flagX[f] + 12.5 / kScale, flagTop - 5 / kScale);
  }
  if (!m_world.built()) return;
  // 3. Hull and legs.
  const LanderBodyState lander = m_world.lander();
  const Eigen::Quaternionf landerTurn = turn(lander.angle);
  const Eigen::Vector3f centre = toWorld(lander.x, lander.y);
  at(kHull).position = centre;
  at(kHull).orientation = landerTurn;
  for (int i = 0; i < 2; ++i) {
    const LanderBodyState leg = m_world.leg(i);
    at(kLegs + i).position = toWorld(leg.x, leg.y);
    at(kLegs + i).orientation = turn(leg.angle);
  }
  // 4. Flames slide out of the hull by their throttle.
  const float hullBottom = static_cast<float>(-10 / kScale);
  const float mainInside = hullBottom + 0.5f * kMainFlameLength + kMainFlameRadius + 0.02f;
  const float mainOut = static_cast<float>(m_lastThrottle.main) * (kMainFlameLength + 2 * kMainFlameRadius + 0.02f);
  at(kMainFlame).position = centre + landerTurn * Eigen::Vector3f(0.0f, 0.0f, mainInside - mainOut);
  at(kMainFlame).orientation = landerTurn;
  const float halfWidth = static_cast<float>((17 - 3 * kSideFlameHeight * kScale / 17) / kScale);
  const float sideInside = halfWidth - 0.5f * kSideFlameLength - kSideFlameRadius - 0.02f;
  const Eigen::Quaternionf sideways =
      landerTurn *
      Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(std::numbers::pi / 2), Eigen::Vector3f::UnitY()));
  for (int f = 0; f < 2; ++f) {
    // Flame 0 is on the +x side: its exhaust leaves there for direction −1.
    const float sign = f == 0 ? 1.0f : -1.0f;
    const bool firing = m_lastThrottle.side > 0.0 && m_lastThrottle.sideDirection == -sign;
    const float out_ =
        firing ? static_cast<float>(m_lastThrottle.side) * (kSideFlameLength + 2 * kSideFlameRadius + 0.02f) : 0.0f;
    at(kSideFlames + f).position =
        centre + landerTurn * Eigen::Vector3f(sign * (sideInside + out_), 0.0f, kSideFlameHeight);
    at(kSideFlames + f).orientation = sideways;
  }
}

}  // namespace dojo::scenes
