// Image collection with a random agent:
//   1. Each env is reset with a seed derived from options.seed (train and test apart), then stepped
//      with uniformly random actions; an ended episode is reset (unseeded: its stream goes on).
//   2. After every reset and every `every`-th step the current image is taken: the chosen camera's
//      depth (blanked drawables set to 0) when the scene has cameras, else the chosen channel of its
//      {C, H, W} observation; times `scale`.
//   3. The first image fixes the size; a scene that changes it later is an error.
#include "core/train/image_collection.h"

#include <cmath>

#include "core/base/camera_frame.h"
#include "core/base/input_error.h"
#include "core/base/rng.h"

namespace dojo::core {

void randomAction(const Space& space, Rng& rng, Eigen::VectorXf& action) {
  const Eigen::Index size =
      space.kind == Space::Kind::Box ? space.low.size() : static_cast<Eigen::Index>(space.nvec.size());
  action.resize(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    if (space.kind == Space::Kind::Box) {
      const float low = std::isfinite(space.low[i]) ? space.low[i] : -1.0f;
      const float high = std::isfinite(space.high[i]) ? space.high[i] : 1.0f;
      action[i] = static_cast<float>(rng.uniform(low, high));
    } else {
      action[i] = static_cast<float>(rng.integer(static_cast<std::uint64_t>(space.nvec[static_cast<std::size_t>(i)])));
    }
  }
}

namespace {

// Takes the current image of one env into a column, fixing or checking the size.
class ImageTaker {
 public:
  ImageTaker(const ImageCollectOptions& options, ImageDataset& dataset) : m_options(options), m_dataset(dataset) {}

  // Resolves the blanked names against the env's drawables.
  void prepare(const Env& env) {
    m_blanked.clear();
    const RenderDescription description = env.renderDescription();
    for (const std::string& name : m_options.blanked) {
      bool found = false;
      for (std::size_t i = 0; i < description.bodies.size(); ++i) {
        const std::string& body = description.bodies[i].name;
        if (body == name || body.rfind(name + "/", 0) == 0) {
          if (m_blanked.size() <= i) m_blanked.resize(description.bodies.size(), 0);
          m_blanked[i] = 1;
          found = true;
        }
      }
      if (!found) throw InputError({.key = "--blank"}, "the scene draws no body named '" + name + "'");
    }
  }

  // The image the env shows now, appended as column `column` of `images`.
  void take(const Env& env, const Eigen::VectorXf& observation, Eigen::MatrixXf& images, int column) {
    env.cameraFrames(m_frames);
    if (!m_frames.empty()) {
      const CameraFrame& frame = pickCamera();
      fixSize(frame.height, frame.width, images);
      for (std::size_t p = 0; p < frame.depth.size(); ++p) {
        const int id = frame.mask.empty() ? -1 : frame.mask[p];
        const bool blank = id >= 0 && static_cast<std::size_t>(id) < m_blanked.size() && m_blanked[id];
        images(static_cast<Eigen::Index>(p), column) = blank ? 0.0f : frame.depth[p] * m_options.scale;
      }
      return;
    }
    const Space& space = env.observationSpace();
    if (space.kind != Space::Kind::Box || space.shape.size() != 3)
      throw InputError({.key = "--scene"},
                       "the scene has no cameras and its observation is not an image (" + space.describe() + ")");
    if (!m_options.blanked.empty())
      throw InputError({.key = "--blank"}, "blanking needs a scene with cameras (it reads their masks)");
    if (m_options.channel < 0 || m_options.channel >= space.shape[0])
      throw InputError({.key = "--channel"}, "the observation has " + std::to_string(space.shape[0]) +
                                                 " channels, got " + std::to_string(m_options.channel));
    fixSize(space.shape[1], space.shape[2], images);
    const Eigen::Index plane = static_cast<Eigen::Index>(space.shape[1]) * space.shape[2];
    images.col(column) = observation.segment(m_options.channel * plane, plane) * m_options.scale;
  }

 private:
  const CameraFrame& pickCamera() const {
    if (m_options.camera.empty()) return m_frames.front();
    std::string names;
    for (const CameraFrame& frame : m_frames) {
      if (frame.name == m_options.camera) return frame;
      names += (names.empty() ? "" : ", ") + frame.name;
    }
    throw InputError({.key = "--camera"}, "no camera named '" + m_options.camera + "' (the scene has " + names + ")");
  }

  void fixSize(int height, int width, Eigen::MatrixXf& images) {
    if (m_dataset.height == 0) {
      m_dataset.height = height;
      m_dataset.width = width;
      images.resize(static_cast<Eigen::Index>(height) * width, images.cols());
    }
    if (height != m_dataset.height || width != m_dataset.width)
      throw InputError({.key = "--scene"}, "the image size changed from " + std::to_string(m_dataset.width) + "×" +
                                               std::to_string(m_dataset.height) + " to " + std::to_string(width) + "×" +
                                               std::to_string(height));
  }

  const ImageCollectOptions& m_options;
  ImageDataset& m_dataset;
  std::vector<CameraFrame> m_frames;
  std::vector<std::uint8_t> m_blanked;
};

// Random episodes in `env` until `count` images fill `images`.
void collectFrom(Env& env, int count, std::uint64_t seed, const ImageCollectOptions& options, ImageTaker& taker,
                 Eigen::MatrixXf& images, int& done, int total, const ImageCollectProgress& progress) {
  images.resize(images.rows(), count);
  if (count == 0) return;
  taker.prepare(env);
  Rng rng(seed);
  Eigen::VectorXf observation, action;
  StepResult step;
  env.reset(seed, observation);
  int kept = 0, sinceKept = 0;
  auto keep = [&](const Eigen::VectorXf& seen) {
    taker.take(env, seen, images, kept++);
    sinceKept = 0;
    if (progress) progress(++done, total);
  };
  keep(observation);
  while (kept < count) {
    randomAction(env.actionSpace(), rng, action);
    env.step(action, step);
    if (step.terminated || step.truncated) {
      env.reset(std::nullopt, observation);
      keep(observation);
    } else if (++sinceKept >= options.every) {
      keep(step.observation);
    }
  }
}

}  // namespace

ImageDataset collectImages(Env& trainEnv, Env& testEnv, const ImageCollectOptions& options,
                           const std::string& sceneText, const ImageCollectProgress& progress) {
  if (options.trainImages < 1) throw InputError({.key = "--images"}, "must be at least 1");
  if (options.testImages < 0) throw InputError({.key = "--test-images"}, "must not be negative");
  if (options.every < 1) throw InputError({.key = "--every"}, "must be at least 1");
  if (!std::isfinite(options.scale) || options.scale == 0.0f)
    throw InputError({.key = "--scale"}, "must be finite and non-zero");
  ImageDataset dataset;
  dataset.channels = 1;
  dataset.scale = options.scale;
  ImageTaker taker(options, dataset);
  int done = 0;
  const int total = options.trainImages + options.testImages;
  collectFrom(trainEnv, options.trainImages, options.seed, options, taker, dataset.train, done, total, progress);
  dataset.test.resize(dataset.train.rows(), 0);
  collectFrom(testEnv, options.testImages, options.seed + 0x9E3779B97F4A7C15ull, options, taker, dataset.test, done,
              total, progress);
  dataset.source = sceneText + ", random agent, seed " + std::to_string(options.seed);
  return dataset;
}

}  // namespace dojo::core
