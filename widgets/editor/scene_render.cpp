#include "widgets/editor/scene_render.h"

#include <filesystem>

#include "core/sim/camera_frustum.h"
#include "core/sim/camera_sensor.h"
#include "core/sim/robot_builder.h"
#include "core/sim/world.h"

namespace dojo::widgets {

int SceneRender::targetOf(const SceneItem& item) const {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i] == item) return static_cast<int>(i);
  return -1;
}

std::vector<int> SceneRender::bodiesNamed(const sim::SceneDescription& scene,
                                          const std::vector<std::string>& names) const {
  std::vector<int> out;
  for (const std::string& name : names) {
    const int target = targetOf(findSceneItem(scene, name));
    if (target >= 0)
      out.insert(out.end(), targets[static_cast<std::size_t>(target)].bodies.begin(),
                 targets[static_cast<std::size_t>(target)].bodies.end());
  }
  return out;
}

std::vector<PlacedVisual> markerVisuals(const sim::SceneMarker& marker) {
  std::vector<PlacedVisual> out;
  core::Pose centre;
  centre.position = marker.position;
  core::BodyVisual visual;
  visual.name = marker.name;
  if (marker.kind == sim::SceneMarker::Kind::Point) {
    visual.shape = core::BodyVisual::Shape::Sphere;
    visual.size = {0.012f, 0.0f, 0.0f};
    visual.color = {1.00f, 0.55f, 0.10f, 0.8f};
    out.push_back({visual, centre});
    return out;
  }
  // Area: a centre handle, then per axis the four edges parallel to it.
  visual.shape = core::BodyVisual::Shape::Box;
  visual.color = {0.20f, 0.75f, 0.90f, 0.55f};
  visual.size = Eigen::Vector3f::Constant(0.02f);
  out.push_back({visual, centre});
  constexpr float kBar = 0.004f;
  const Eigen::Vector3f half = 0.5f * marker.size;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    visual.size = Eigen::Vector3f::Constant(kBar);
    visual.size[axis] = std::max(marker.size[axis], kBar);
    for (float su : {-1.0f, 1.0f})
      for (float sv : {-1.0f, 1.0f}) {
        core::Pose edge = centre;
        edge.position[u] += su * half[u];
        edge.position[v] += sv * half[v];
        out.push_back({visual, edge});
      }
  }
  return out;
}

namespace {

// Appends one drawable with its pose and returns its draw-list index.
int append(SceneRender& render, core::BodyVisual visual, const core::Pose& pose) {
  render.description.bodies.push_back(std::move(visual));
  render.poses.poses.push_back(pose);
  return static_cast<int>(render.description.bodies.size()) - 1;
}

// The scene's camera sensors as translucent frusta (10 cm deep) at their start poses: on the body or
// robot link drawn under the mount's name, or in the world. Drawn only; they are no edit target.
void appendCameraFrustums(SceneRender& render, const sim::SceneDescription& scene) {
  constexpr float kFrustumDepth = 0.1f;
  const std::size_t drawn = render.description.bodies.size();
  for (const sim::SceneCamera& camera : scene.cameras) {
    core::Pose mount;
    if (!camera.config.mount.empty()) {
      bool found = false;
      for (std::size_t i = 0; i < drawn && !found; ++i)
        if (render.description.bodies[i].name == camera.config.mount) {
          mount = render.poses.poses[i];
          found = true;
        }
      if (!found) continue;
    }
    const sim::CameraSample nominal = sim::nominalCameraSample(camera.config);
    append(render, sim::cameraFrustumVisual(camera.config, kFrustumDepth, camera.name),
           sim::composePoses(mount, nominal.extrinsic));
  }
}

}  // namespace

SceneRender renderScene(const sim::SceneDescription& scene) {
  SceneRender render;
  // Bodies: their shape as the simulation draws it.
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
    const sim::BodySpec& body = scene.bodies[static_cast<std::size_t>(i)];
    const int index = append(render, sim::shapeVisual(body.shape, body.name, body.color), body.pose);
    render.targets.push_back({.bodies = {index}, .pose = body.pose, .movable = true});
    render.items.push_back({SceneItem::Kind::Body, i});
  }
  // Robots: built one by one so that a robot with bad parameters only loses its own links.
  for (int r = 0; r < static_cast<int>(scene.robots.size()); ++r) {
    const sim::SceneRobot& robot = scene.robots[static_cast<std::size_t>(r)];
    EditTarget target{.bodies = {}, .pose = robot.pose, .movable = true};
    try {
      sim::World world(scene.world);
      const auto& builder = sim::robotBuilderRegistry().find(robot.builder, {.key = "builder"}, "robot builder");
      world.addRobot(sim::buildRobot(builder, robot.params, robot.pose, robot.name,
                                     std::filesystem::path(scene.file).parent_path()));
      const std::vector<core::BodyVisual> visuals = world.visuals();
      std::vector<core::Pose> poses;
      world.poses(poses);
      for (std::size_t l = 0; l < visuals.size(); ++l) target.bodies.push_back(append(render, visuals[l], poses[l]));
    } catch (const std::exception& e) {
      render.errors.push_back(robot.name + ": " + e.what());
    }
    render.targets.push_back(target);
    render.items.push_back({SceneItem::Kind::Robot, r});
  }
  // Markers: translucent, selectable and movable like bodies.
  for (int m = 0; m < static_cast<int>(scene.markers.size()); ++m) {
    const sim::SceneMarker& marker = scene.markers[static_cast<std::size_t>(m)];
    EditTarget target{.bodies = {}, .pose = {}, .movable = true};
    target.pose.position = marker.position;
    for (PlacedVisual& placed : markerVisuals(marker))
      target.bodies.push_back(append(render, std::move(placed.visual), placed.pose));
    render.targets.push_back(target);
    render.items.push_back({SceneItem::Kind::Marker, m});
  }
  appendCameraFrustums(render, scene);
  // Camera: looking at the middle of the bodies (where new items go), far enough to see everything.
  if (!render.poses.poses.empty()) {
    const auto bounds = [&](std::size_t count) {
      Eigen::Vector3f lo = render.poses.poses.front().position, hi = lo;
      for (std::size_t i = 0; i < count; ++i)
        lo = lo.cwiseMin(render.poses.poses[i].position), hi = hi.cwiseMax(render.poses.poses[i].position);
      return std::pair{lo, hi};
    };
    const auto [lo, hi] = bounds(render.poses.poses.size());
    const auto [bodyLo, bodyHi] = bounds(scene.bodies.empty() ? render.poses.poses.size() : scene.bodies.size());
    render.description.cameraTarget = 0.5f * (bodyLo + bodyHi);
    render.description.cameraDistance = std::max(1.0f, 1.5f * (hi - lo).norm());
  }
  return render;
}

}  // namespace dojo::widgets
