// Scene checks for the editor.
//
// 1. The description is built into a World at its start pose; Bullet's closest-point queries
//    (World::contactPairs, collision filters ignored: the editor shows geometry) give every pair of
//    colliders within a 2 mm touch margin and its penetration depth.
// 2. Overlap: a pair deeper than the tolerance, except static against static and a robot's own
//    parts. Several colliders of one robot against the same thing give one warning (the deepest).
// 3. Outside the workspace: a body's or robot base's centre outside the box (the scene's area
//    marker "workspace" when there is one); planes are infinite and never outside.
// 4. Mass ratio: dynamic bodies and moving robot parts (link masses; a fixed base has none) that
//    touch, heavier / lighter above the limit; per pair of names the largest ratio.
// 5. Order: overlaps, then outside, then mass ratios; within a kind by the scene order of the
//    names (bodies in file order, then robots).
#include "core/sim/scene_checks.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace dojo::sim {
namespace {

constexpr float kTouchMargin = 0.002f;

// Formats with printf rules into a string.
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

// A length in millimetres with a sensible number of digits.
std::string millimetres(float metres) {
  const float mm = metres * 1000.0f;
  return mm < 10.0f ? format("%.1f mm", static_cast<double>(mm)) : format("%.0f mm", static_cast<double>(mm));
}

// What the checks need to know about one collider.
struct Part {
  /// Index in scene order: bodies first, then robots.
  int owner = 0;
  std::string name;
  /// The link's name for robot parts ("" for bodies).
  std::string link;
  float mass = 0.0f;
  bool isStatic = false;
};

Part describe(const SceneDescription& scene, const World& world, const ColliderRef& ref) {
  Part part;
  if (ref.body >= 0) {
    const BodySpec& body = world.bodySpec(ref.body);
    part = {.owner = ref.body, .name = body.name, .mass = body.mass, .isStatic = body.mass <= 0.0f};
  } else {
    const RobotSpec& spec = world.robot(ref.robot).spec();
    const bool base = ref.link < 0;
    part = {.owner = static_cast<int>(scene.bodies.size()) + ref.robot,
            .name = scene.robots[static_cast<std::size_t>(ref.robot)].name,
            .link = base ? "base" : spec.links[static_cast<std::size_t>(ref.link)].name,
            .mass = base ? spec.baseMass : spec.links[static_cast<std::size_t>(ref.link)].mass,
            .isStatic = base && spec.baseMass <= 0.0f};
  }
  return part;
}

// The name with its link for robot parts: "icub (left_palm)".
std::string partLabel(const Part& part) { return part.link.empty() ? part.name : part.name + " (" + part.link + ")"; }

}  // namespace

std::vector<SceneWarning> checkScene(const SceneDescription& scene, const SceneCheckOptions& options) {
  World world(scene.world);
  buildWorld(scene, world);

  // Overlaps and mass ratios, keyed by the pair of owners so that each pair is reported once.
  struct Worst {
    float value = 0.0f;
    Part a;
    Part b;
  };
  std::map<std::pair<int, int>, Worst> overlaps;
  std::map<std::pair<int, int>, Worst> ratios;
  for (const ContactPair& pair : world.contactPairs(kTouchMargin)) {
    Part a = describe(scene, world, pair.a);
    Part b = describe(scene, world, pair.b);
    if (a.isStatic && b.isStatic) continue;
    if (a.owner > b.owner) std::swap(a, b);
    const std::pair<int, int> key(a.owner, b.owner);
    if (pair.penetration > options.overlapTolerance) {
      Worst& worst = overlaps[key];
      if (pair.penetration > worst.value) worst = {pair.penetration, a, b};
    }
    if (!a.isStatic && !b.isStatic && a.mass > 0.0f && b.mass > 0.0f) {
      const float ratio = std::max(a.mass, b.mass) / std::min(a.mass, b.mass);
      Worst& worst = ratios[key];
      if (ratio > options.maxMassRatio && ratio > worst.value) worst = {ratio, a, b};
    }
  }

  std::vector<SceneWarning> out;
  out.reserve(overlaps.size() + scene.bodies.size() + scene.robots.size() + ratios.size());
  for (const auto& [key, worst] : overlaps)
    out.push_back({.kind = SceneWarning::Kind::Overlap,
                   .names = {worst.a.name, worst.b.name},
                   .message = partLabel(worst.a) + " and " + partLabel(worst.b) + " overlap by " +
                              millimetres(worst.value) + " at the start"});

  // Centres outside the workspace box (planes excepted).
  Eigen::Vector3f low = options.workspaceMin;
  Eigen::Vector3f high = options.workspaceMax;
  if (const SceneMarker* marker = scene.findMarker("workspace"); marker && marker->kind == SceneMarker::Kind::Area) {
    low = marker->position - marker->size / 2.0f;
    high = marker->position + marker->size / 2.0f;
  }
  auto outside = [&](const std::string& name, const Eigen::Vector3f& centre) {
    if ((centre.array() >= low.array()).all() && (centre.array() <= high.array()).all()) return;
    out.push_back({.kind = SceneWarning::Kind::OutsideWorkspace,
                   .names = {name},
                   .message = format("%s is outside the workspace: its centre (%.2f, %.2f, %.2f) m is not within "
                                     "(%.2f, %.2f, %.2f) to (%.2f, %.2f, %.2f) m",
                                     name.c_str(), centre.x(), centre.y(), centre.z(), low.x(), low.y(), low.z(),
                                     high.x(), high.y(), high.z())});
  };
  for (const BodySpec& body : scene.bodies)
    if (body.shape.kind != ShapeKind::Plane) outside(body.name, body.pose.position);
  for (const SceneRobot& robot : scene.robots) outside(robot.name, robot.pose.position);

  for (const auto& [key, worst] : ratios) {
    if (worst.value <= 0.0f) continue;
    const Part& heavy = worst.a.mass >= worst.b.mass ? worst.a : worst.b;
    const Part& light = worst.a.mass >= worst.b.mass ? worst.b : worst.a;
    out.push_back({.kind = SceneWarning::Kind::MassRatio,
                   .names = {worst.a.name, worst.b.name},
                   .message = format("%s (%g kg) and %s (%g kg) touch with a mass ratio of %.0f (limit %.0f); the "
                                     "contact may jitter or sink",
                                     partLabel(heavy).c_str(), static_cast<double>(heavy.mass),
                                     partLabel(light).c_str(), static_cast<double>(light.mass),
                                     static_cast<double>(worst.value), static_cast<double>(options.maxMassRatio))});
  }
  return out;
}

}  // namespace dojo::sim
