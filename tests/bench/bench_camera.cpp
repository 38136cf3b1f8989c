// Camera benchmark: 64 × 64 depth images of the grasping scene (gripper-spec §7: a floor and 5
// objects of 3 convex hulls each, seen by the seed's eye-in-hand camera) rendered by the camera
// rasterizer, and the same image made by Bullet's btCollisionWorld::rayTest, one ray per pixel
// (4096 rays), in the same run, so the ratio holds on a shared, noisy machine. Also compares the
// two images (mean depth difference where both see something; mask against the ray's body).
// Prints Markdown tables; never fails on time. Target (§7): depth render ≤ 0.2 ms per image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <numbers>
#include <vector>

#include "bench_helpers.h"
#include "core/base/rng.h"
#include "core/sim/bullet_convert.h"
#include "core/sim/camera_sensor.h"
#include "core/sim/world.h"

namespace dojo::bench {
namespace {

using sim::Pose;

// The hull of `points` random points on an ellipsoid with semi-axes in [8, 30] mm (§1.4's parts).
Eigen::Matrix3Xf ellipsoidPart(core::Rng& rng, int points) {
  const Eigen::Vector3f axes(static_cast<float>(rng.uniform(0.008, 0.03)), static_cast<float>(rng.uniform(0.008, 0.03)),
                             static_cast<float>(rng.uniform(0.008, 0.03)));
  Eigen::Matrix3Xf out(3, points);
  for (int i = 0; i < points; ++i) {
    Eigen::Vector3f d(static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                      static_cast<float>(rng.normal()));
    out.col(i) = d.normalized().cwiseProduct(axes) * static_cast<float>(rng.uniform(0.8, 1.0));
  }
  return out;
}

// The floor at z = −0.196 and 5 objects of 3 hull parts (15 static convex meshes) around the origin.
void buildGraspScene(sim::World& world) {
  world.addBody({.name = "floor",
                 .shape = {sim::ShapeKind::Plane, Eigen::Vector3f(2, 2, 0)},
                 .pose = {.position = Eigen::Vector3f(0, 0, -0.196f)}});
  core::Rng rng(2024);
  for (int object = 0; object < 5; ++object) {
    const Eigen::Vector3f centre(static_cast<float>(rng.uniform(-0.06, 0.06)),
                                 static_cast<float>(rng.uniform(-0.06, 0.06)), -0.196f + 0.03f);
    for (int part = 0; part < 3; ++part) {
      sim::BodySpec body{.name = "object" + std::to_string(object) + "_" + std::to_string(part)};
      body.shape.kind = sim::ShapeKind::ConvexMesh;
      body.shape.vertices = ellipsoidPart(rng, 20);
      body.pose.position = centre + Eigen::Vector3f(static_cast<float>(rng.uniform(-0.015, 0.015)),
                                                    static_cast<float>(rng.uniform(-0.015, 0.015)),
                                                    static_cast<float>(rng.uniform(-0.01, 0.01)));
      body.pose.orientation = Eigen::Quaternionf::UnitRandom();
      body.color = Eigen::Vector4f(0.3f + 0.1f * object, 0.5f, 0.7f - 0.1f * object, 1.0f);
      world.addBody(body);
    }
  }
}

// The seed's eye-in-hand camera on a gripper pointing down at (0, 0, 0.2).
sim::CameraConfig seedCamera() {
  sim::CameraConfig config;
  const Pose gripper{.position = Eigen::Vector3f(0, 0, 0.2f), .orientation = Eigen::Quaternionf(0, 1, 0, 0)};
  const Pose extrinsic{.position = Eigen::Vector3f(0, 0.0573f, 0.0451f),
                       .orientation = Eigen::Quaternionf(0.0f, 0.0f, -0.1305f, 0.9914f).normalized()};
  const Pose camera = sim::composePoses(gripper, extrinsic);
  config.position = {camera.position.x(), camera.position.y(), camera.position.z()};
  config.rotation = {camera.orientation.w(), camera.orientation.x(), camera.orientation.y(), camera.orientation.z()};
  return config;
}

// The world's bodies in a plain Bullet collision world, for ray casting.
struct RayWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;

  explicit RayWorld(const sim::World& source) {
    for (int b = 0; b < source.numBodies(); ++b) {
      shapes.push_back(sim::makeCollisionShape(source.bodySpec(b).shape));
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(shapes.back().get());
      object->setWorldTransform(sim::detail::toBt(source.bodyPose(b)));
      object->setUserIndex(b);
      world.addCollisionObject(object.get());
      objects.push_back(std::move(object));
    }
    world.updateAabbs();
  }
  ~RayWorld() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }

  // One ray per pixel: z-depth (the ray is scaled so its end lies on the far plane) and the body hit.
  void render(const Pose& camera, const sim::CameraIntrinsics& k, sim::CameraImage& image) {
    image.width = k.width;
    image.height = k.height;
    image.depth.assign(static_cast<std::size_t>(k.width * k.height), static_cast<float>(k.far));
    image.mask.assign(static_cast<std::size_t>(k.width * k.height), -1);
    const btVector3 from = sim::detail::toBt(camera.position);
    for (int r = 0; r < k.height; ++r)
      for (int c = 0; c < k.width; ++c) {
        const Eigen::Vector3f ray(static_cast<float>((c + 0.5 - k.cx) / k.fx),
                                  static_cast<float>((r + 0.5 - k.cy) / k.fy), 1.0f);
        const btVector3 to =
            sim::detail::toBt(camera.position + camera.orientation * (ray * static_cast<float>(k.far)));
        btCollisionWorld::ClosestRayResultCallback hit(from, to);
        world.rayTest(from, to, hit);
        if (!hit.hasHit()) continue;
        image.depth[static_cast<std::size_t>(r * k.width + c)] = static_cast<float>(hit.m_closestHitFraction * k.far);
        image.mask[static_cast<std::size_t>(r * k.width + c)] = hit.m_collisionObject->getUserIndex();
      }
  }
};

// This thread's CPU time, s (what the work cost, whatever else the machine runs).
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall-clock and CPU time per call of `work`, ms, over at least `seconds` of wall time and `minCalls` calls.
struct CallTime {
  double wallMs = 1e30;
  double cpuMs = 1e30;
};
template <class Work>
CallTime timePerCall(Work work, double seconds, int minCalls) {
  long long calls = 0;
  const double start = nowSeconds();
  const double cpuStart = threadCpuSeconds();
  double elapsed = 0.0;
  while (elapsed < seconds || calls < minCalls) {
    work();
    ++calls;
    elapsed = nowSeconds() - start;
  }
  const auto n = static_cast<double>(calls);
  return {1000.0 * elapsed / n, 1000.0 * (threadCpuSeconds() - cpuStart) / n};
}

// The faster of two measurements, per column.
CallTime best(const CallTime& a, const CallTime& b) {
  return {std::min(a.wallMs, b.wallMs), std::min(a.cpuMs, b.cpuMs)};
}

}  // namespace
}  // namespace dojo::bench

int main() {
  using namespace dojo;
  using namespace dojo::bench;
  sim::World world;
  buildGraspScene(world);
  sim::CameraSensor camera(world, [] {
    sim::CameraConfig c = seedCamera();
    c.focalJitter = c.principalJitter = c.translationJitter = c.rotationJitter = 0.0;
    return c;
  }());
  RayWorld rays(world);
  const Pose cameraPose = camera.worldPose(world);
  const sim::CameraIntrinsics& k = camera.sample().intrinsics;

  // Interleave the three measurements twice so that machine load hits them alike.
  sim::CameraImage depthImage, rgbdImage, rayImage;
  CallTime depth, rgbd, ray;
  for (int round = 0; round < 2; ++round) {
    depth = best(depth, timePerCall([&] { camera.render(world, depthImage, false); }, 1.0, 100));
    rgbd = best(rgbd, timePerCall([&] { camera.render(world, rgbdImage, true); }, 1.0, 100));
    ray = best(ray, timePerCall([&] { rays.render(cameraPose, k, rayImage); }, 1.0, 5));
  }

  // How the two images compare: depth where both hit, and whether they name the same body.
  double difference = 0.0;
  int both = 0, sameBody = 0, hitsOnlyOne = 0;
  for (std::size_t i = 0; i < depthImage.depth.size(); ++i) {
    const bool a = depthImage.mask[i] >= 0, b = rayImage.mask[i] >= 0;
    if (a != b) ++hitsOnlyOne;
    if (!a || !b) continue;
    ++both;
    difference += std::abs(depthImage.depth[i] - rayImage.depth[i]);
    sameBody += depthImage.mask[i] == rayImage.mask[i];
  }

  std::printf("## Camera: 64 x 64 depth of a floor and 5 objects of 3 hulls (%d triangles)\n\n",
              camera.geometry().numTriangles());
  Table table({"method", "wall ms per image", "CPU ms per image", "images/s (CPU)", "vs ray casting (CPU)"});
  table.row({"rasterizer, depth + mask", format("%.4f", depth.wallMs), format("%.4f", depth.cpuMs),
             format("%.0f", 1000.0 / depth.cpuMs), format("%.1fx faster", ray.cpuMs / depth.cpuMs)});
  table.row({"rasterizer, depth + mask + RGB", format("%.4f", rgbd.wallMs), format("%.4f", rgbd.cpuMs),
             format("%.0f", 1000.0 / rgbd.cpuMs), format("%.1fx faster", ray.cpuMs / rgbd.cpuMs)});
  table.row({"btCollisionWorld::rayTest x 4096", format("%.3f", ray.wallMs), format("%.3f", ray.cpuMs),
             format("%.0f", 1000.0 / ray.cpuMs), "1x"});
  std::printf("\nTarget (gripper-spec §7): depth render <= 0.2 ms per image: %s (CPU), %s (wall clock).\n",
              depth.cpuMs <= 0.2 ? "met" : "NOT met", depth.wallMs <= 0.2 ? "met" : "NOT met");
  std::printf(
      "Against the ray image: %d pixels where both see something, mean |depth difference| %.2f mm "
      "(Bullet's 4 mm hull margin), same body at %.1f %% of them, %d pixels seen by only one.\n",
      both, both ? 1000.0 * difference / both : 0.0, both ? 100.0 * sameBody / both : 0.0, hitsOnlyOne);
  return 0;
}
