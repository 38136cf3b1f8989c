// Replay camera benchmark: bytes per recorded step of a replay's camera images (replay format
// version 2: 16-bit depth, RGB, mask, zstd level 3) for a 64 × 64 camera over a tray on a table
// into which three objects fall, against the raw 7 bytes per pixel; depth only, depth + mask and
// all three. Also the encode time per step. Prints Markdown tables; never fails on time.
#include <cstdio>
#include <vector>

#include "bench_helpers.h"
#include "core/sim/camera_scene_file.h"
#include "core/sim/scene_file.h"
#include "core/sim/world.h"
#include "core/train/replay_file.h"

namespace dojo::bench {
namespace {

// Tray on a table, three objects dropping in, a camera 0.6 m above looking down (64 × 64).
const char* kScene = R"(bodies:
  - {name: floor, shape: plane, size: [3, 3], static: true}
  - {name: table, shape: box, size: [0.8, 0.6, 0.4], static: true, position: [0, 0, 0.2], color: [0.6, 0.45, 0.3, 1]}
  - {name: tray_n, shape: box, size: [0.4, 0.02, 0.06], static: true, position: [0, 0.15, 0.43]}
  - {name: tray_s, shape: box, size: [0.4, 0.02, 0.06], static: true, position: [0, -0.15, 0.43]}
  - {name: tray_e, shape: box, size: [0.02, 0.3, 0.06], static: true, position: [0.2, 0, 0.43]}
  - {name: tray_w, shape: box, size: [0.02, 0.3, 0.06], static: true, position: [-0.2, 0, 0.43]}
  - {name: ball, shape: sphere, size: [0.035], mass: 0.1, position: [-0.09, 0.05, 0.6], color: [0.85, 0.2, 0.2, 1]}
  - {name: can, shape: cylinder, size: [0.03, 0.09], mass: 0.1, position: [0.08, 0.04, 0.7], color: [0.2, 0.5, 0.85, 1]}
  - {name: block, shape: box, size: [0.06, 0.04, 0.05], mass: 0.1, position: [0.02, -0.07, 0.8], color: [0.25, 0.75, 0.3, 1]}
cameras:
  - {name: overview, position: [0, 0, 1.05], rotation: [0, 1, 0, 0], near: 0.3, far: 1.2, focal_jitter: 0, principal_jitter: 0}
)";

// A T-step episode whose camera track holds the rendered frames with the given image kinds.
core::ReplayEpisode recordEpisode(int steps, bool rgb, bool mask) {
  const sim::SceneDescription scene = sim::parseSceneText(kScene, "bench_tray.yaml");
  sim::World world;
  sim::buildWorld(scene, world);
  std::vector<sim::CameraSensor> cameras = sim::makeSceneCameras(scene, world);
  core::ReplayEpisode e;
  e.header.render.bodies.resize(1);
  e.poses = Eigen::MatrixXf::Zero(core::kReplayPoseFloats, steps);
  e.observations = Eigen::MatrixXf::Zero(1, steps);
  e.actions = Eigen::MatrixXf::Zero(1, steps);
  e.rewards = Eigen::VectorXf::Zero(steps);
  e.termValues = Eigen::MatrixXd::Zero(0, steps);
  sim::CameraImage image;
  core::CameraFrame frame;
  core::ReplayCameraTrack track;
  for (int t = 0; t < steps; ++t) {
    world.step();
    cameras[0].render(world, image, rgb);
    frame.name = "overview";
    frame.width = image.width;
    frame.height = image.height;
    frame.nearPlane = static_cast<float>(cameras[0].config().near);
    frame.farPlane = static_cast<float>(cameras[0].config().far);
    frame.depth = image.depth;
    frame.rgb = rgb ? image.rgb : std::vector<std::uint8_t>{};
    frame.mask = mask ? image.mask : std::vector<std::int32_t>{};
    if (t == 0) {
      track = core::ReplayCameraTrack::layoutOf(frame);
      track.reserveSteps(steps);
    }
    track.store(t, frame);
  }
  e.cameras.push_back(track);
  return e;
}

}  // namespace
}  // namespace dojo::bench

int main() {
  using namespace dojo;
  const int steps = 500;
  std::printf("## Replay camera images (64 x 64 camera, %d steps of objects falling into a tray)\n\n", steps);
  bench::Table table({"images", "raw bytes/step", "file bytes/step", "ratio", "encode µs/step"});
  for (const auto& [name, rgb, mask] : {std::tuple{"depth", false, false}, std::tuple{"depth + mask", false, true},
                                        std::tuple{"depth + RGB + mask", true, true}}) {
    const core::ReplayEpisode episode = bench::recordEpisode(steps, rgb, mask);
    core::ReplayEpisode empty = episode;
    empty.cameras.clear();
    const double start = bench::nowSeconds();
    const std::string bytes = core::encodeReplay(episode);
    const double seconds = bench::nowSeconds() - start;
    const std::size_t base = core::encodeReplay(empty).size();
    const double raw = static_cast<double>(episode.cameras[0].bytesPerStep());
    const double perStep = static_cast<double>(bytes.size() - base) / steps;
    table.row({name, bench::format("%.0f", raw), bench::format("%.0f", perStep), bench::format("%.1f", raw / perStep),
               bench::format("%.1f", 1e6 * seconds / steps)});
  }
  return 0;
}
