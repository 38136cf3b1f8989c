// Replay files: encoding and decoding of one recorded episode.
//
// 1. The payload (header fields, then the per-step arrays column-major, one array at a time so
//    zstd sees long runs of similar values) is compressed with zstd as one frame.
// 2. The container holds the uncompressed size and the compressed frame, wrapped by BinaryWriter's
//    DOJOREPL container, whose checksum covers the compressed bytes: corruption is caught before
//    zstd ever sees the data.
// 3. Decoding names the field being read in every error, bounds every count before allocating,
//    and validates all shapes against the header, so a hostile file cannot crash the reader.
#include "core/train/replay_file.h"

#include <zstd.h>
#include <cmath>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/input_error.h"

namespace dojo::core {
namespace {

// Upper bounds that no real recording reaches; they keep a corrupt count from allocating gigabytes.
constexpr std::uint64_t kMaxPayloadBytes = 2ull << 30;
constexpr std::uint32_t kMaxBodies = 100000;
constexpr std::uint32_t kMaxTerms = 10000;
constexpr std::int64_t kMaxMeshVertices = 50'000'000;

// Runs `read` and re-throws its InputError with `field` as the error's key.
template <class F>
auto readField(const std::string& source, const char* field, F&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError({source, 0, 0, field}, e.message());
  }
}

void writeVector3(BinaryWriter& out, const Eigen::Vector3f& v) {
  for (int i = 0; i < 3; ++i) out.write<float>(v[i]);
}

Eigen::Vector3f readVector3(BinaryReader& in) {
  Eigen::Vector3f v;
  for (int i = 0; i < 3; ++i) v[i] = in.read<float>();
  return v;
}

void writeRender(BinaryWriter& out, const RenderDescription& render) {
  out.write<std::uint32_t>(static_cast<std::uint32_t>(render.bodies.size()));
  for (const BodyVisual& body : render.bodies) {
    out.writeString(body.name);
    out.write<std::uint8_t>(static_cast<std::uint8_t>(body.shape));
    writeVector3(out, body.size);
    for (int i = 0; i < 4; ++i) out.write<float>(body.color[i]);
    out.writeMatrix(body.meshVertices);
    out.writeMatrix(body.meshTriangles);
  }
  writeVector3(out, render.cameraTarget);
  out.write<float>(render.cameraDistance);
}

RenderDescription readRender(BinaryReader& in, const std::string& source) {
  RenderDescription render;
  const auto count = in.read<std::uint32_t>();
  if (count > kMaxBodies) in.corrupt("body count " + std::to_string(count));
  render.bodies.resize(count);
  for (BodyVisual& body : render.bodies) {
    body.name = in.readString();
    const auto shape = in.read<std::uint8_t>();
    if (shape > static_cast<std::uint8_t>(BodyVisual::Shape::Mesh)) in.corrupt("shape " + std::to_string(shape));
    body.shape = static_cast<BodyVisual::Shape>(shape);
    body.size = readVector3(in);
    for (int i = 0; i < 4; ++i) body.color[i] = in.read<float>();
    body.meshVertices = in.readMatrix<Eigen::Matrix3Xf>(3);
    body.meshTriangles = in.readMatrix<Eigen::Matrix3Xi>(3);
    if (body.meshVertices.cols() > kMaxMeshVertices) in.corrupt("mesh size");
    // Triangles must index existing vertices, or a viewport would read out of bounds.
    if (body.meshTriangles.size() > 0 &&
        (body.meshTriangles.minCoeff() < 0 || body.meshTriangles.maxCoeff() >= body.meshVertices.cols()))
      throw InputError({source, 0, 0, "render.bodies." + body.name}, "mesh triangle indexes a missing vertex");
  }
  render.cameraTarget = readVector3(in);
  render.cameraDistance = in.read<float>();
  return render;
}

void writeHeader(BinaryWriter& out, const ReplayHeader& h) {
  out.writeString(h.sceneId);
  out.writeString(h.algorithmId);
  out.writeString(h.runId);
  out.writeString(h.behaviourName);
  out.write<std::int32_t>(h.behaviour);
  out.write<std::int32_t>(h.agent);
  out.write<std::int64_t>(h.runStep);
  out.write<std::int64_t>(h.episode);
  out.write<std::uint64_t>(h.seed);
  out.write<std::uint8_t>(static_cast<std::uint8_t>(h.source));
  out.writeString(h.reasons);
  out.write<double>(h.timeStepSeconds);
  out.write<double>(h.recordedReturn);
  const std::uint8_t flags = (h.terminated ? 1 : 0) | (h.truncated ? 2 : 0) | (h.success ? 4 : 0) |
                             (h.observationsNormalized ? 8 : 0) | (h.weightsChanged ? 16 : 0);
  out.write<std::uint8_t>(flags);
  writeRender(out, h.render);
  out.write<std::uint32_t>(static_cast<std::uint32_t>(h.terms.size()));
  for (const ReplayTerm& term : h.terms) {
    out.writeString(term.key);
    out.writeString(term.label);
    out.write<double>(term.weight);
  }
}

ReplayHeader readHeader(BinaryReader& in, const std::string& source) {
  ReplayHeader h;
  h.sceneId = readField(source, "scene_id", [&] { return in.readString(); });
  h.algorithmId = readField(source, "algorithm_id", [&] { return in.readString(); });
  h.runId = readField(source, "run_id", [&] { return in.readString(); });
  h.behaviourName = readField(source, "behaviour", [&] { return in.readString(); });
  readField(source, "ids", [&] {
    h.behaviour = in.read<std::int32_t>();
    h.agent = in.read<std::int32_t>();
    h.runStep = in.read<std::int64_t>();
    h.episode = in.read<std::int64_t>();
    h.seed = in.read<std::uint64_t>();
    return 0;
  });
  const auto source8 = readField(source, "source", [&] { return in.read<std::uint8_t>(); });
  if (source8 > 1) throw InputError({source, 0, 0, "source"}, "unknown episode source " + std::to_string(source8));
  h.source = static_cast<ReplaySource>(source8);
  h.reasons = readField(source, "reasons", [&] { return in.readString(); });
  h.timeStepSeconds = readField(source, "time_step", [&] { return in.read<double>(); });
  h.recordedReturn = readField(source, "return", [&] { return in.read<double>(); });
  const auto flags = readField(source, "flags", [&] { return in.read<std::uint8_t>(); });
  h.terminated = flags & 1;
  h.truncated = flags & 2;
  h.success = flags & 4;
  h.observationsNormalized = flags & 8;
  h.weightsChanged = flags & 16;
  h.render = readField(source, "render", [&] { return readRender(in, source); });
  readField(source, "terms", [&] {
    const auto count = in.read<std::uint32_t>();
    if (count > kMaxTerms) in.corrupt("term count " + std::to_string(count));
    h.terms.resize(count);
    for (ReplayTerm& term : h.terms) {
      term.key = in.readString();
      term.label = in.readString();
      term.weight = in.read<double>();
    }
    return 0;
  });
  return h;
}

}  // namespace

void ReplayEpisode::poseSnapshot(int t, PoseSnapshot& out) const {
  const int n = bodies();
  out.poses.resize(static_cast<std::size_t>(n));
  const float* column = poses.col(t).data();
  for (int i = 0; i < n; ++i) {
    const float* p = column + i * kReplayPoseFloats;
    Pose& pose = out.poses[static_cast<std::size_t>(i)];
    pose.position = Eigen::Vector3f(p[0], p[1], p[2]);
    pose.orientation = Eigen::Quaternionf(p[3], p[4], p[5], p[6]);
  }
}

void packPoses(const PoseSnapshot& snapshot, int bodies, float* column) {
  const int n = std::min<int>(bodies, static_cast<int>(snapshot.poses.size()));
  for (int i = 0; i < n; ++i) {
    const Pose& pose = snapshot.poses[static_cast<std::size_t>(i)];
    float* p = column + i * kReplayPoseFloats;
    p[0] = pose.position.x();
    p[1] = pose.position.y();
    p[2] = pose.position.z();
    p[3] = pose.orientation.w();
    p[4] = pose.orientation.x();
    p[5] = pose.orientation.y();
    p[6] = pose.orientation.z();
  }
}

void ReplayEpisode::cameraFrames(int t, std::vector<CameraFrame>& out) const {
  out.resize(cameras.size());
  for (std::size_t c = 0; c < cameras.size(); ++c) cameras[c].frameAt(t, out[c]);
}

void ReplayEpisode::setPoses(int t, const PoseSnapshot& snapshot) {
  packPoses(snapshot, bodies(), poses.col(t).data());
}

void validateReplay(const ReplayEpisode& e, const std::string& source) {
  // Every per-step array has one column per step, and its rows agree with the header.
  const auto fail = [&](const std::string& field, const std::string& message) {
    throw InputError({source, 0, 0, field}, message);
  };
  const Eigen::Index steps = e.rewards.size();
  const auto bodies = static_cast<Eigen::Index>(e.header.render.bodies.size());
  if (e.poses.rows() != bodies * kReplayPoseFloats)
    fail("poses", "has " + std::to_string(e.poses.rows()) + " rows, expected " +
                      std::to_string(bodies * kReplayPoseFloats) + " for " + std::to_string(bodies) + " bodies");
  if (e.poses.cols() != steps)
    fail("poses", "has " + std::to_string(e.poses.cols()) + " steps, expected " + std::to_string(steps));
  if (e.observations.cols() != steps)
    fail("observations", "has " + std::to_string(e.observations.cols()) + " steps, expected " + std::to_string(steps));
  if (e.actions.cols() != steps)
    fail("actions", "has " + std::to_string(e.actions.cols()) + " steps, expected " + std::to_string(steps));
  if (e.termValues.cols() != steps)
    fail("term_values", "has " + std::to_string(e.termValues.cols()) + " steps, expected " + std::to_string(steps));
  if (e.termValues.rows() != static_cast<Eigen::Index>(e.header.terms.size()))
    fail("term_values", "has " + std::to_string(e.termValues.rows()) + " terms, the header lists " +
                            std::to_string(e.header.terms.size()));
  for (const ReplayCameraTrack& track : e.cameras) {
    const std::size_t n = track.pixels() * static_cast<std::size_t>(steps);
    if (track.depth.size() < n || (track.hasRgb && track.rgb.size() < 3 * n) ||
        (track.hasMask && track.mask.size() < n))
      fail("cameras." + track.name, "holds fewer than " + std::to_string(steps) + " steps of images");
  }
  if (!std::isfinite(e.header.timeStepSeconds) || e.header.timeStepSeconds <= 0.0)
    fail("time_step", "must be a positive number of seconds");
  if (!std::isfinite(e.header.render.cameraDistance) || e.header.render.cameraDistance <= 0.0f)
    fail("render.camera_distance", "must be a positive distance in metres");
}

std::string encodeReplay(const ReplayEpisode& episode, int compressionLevel) {
  validateReplay(episode, "replay being written");

  // The payload: header, then each per-step array in one piece.
  BinaryWriter payload;
  writeHeader(payload, episode.header);
  payload.writeMatrix(episode.poses);
  payload.writeMatrix(episode.observations);
  payload.writeMatrix(episode.actions);
  payload.writeMatrix(episode.rewards);
  payload.writeMatrix(episode.termValues);
  writeCameraTracks(payload, episode.cameras, episode.steps());

  // One zstd frame, then the checksummed container around its size and bytes.
  const std::string& raw = payload.bytes();
  std::string compressed(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t size =
      ZSTD_compress(compressed.data(), compressed.size(), raw.data(), raw.size(), compressionLevel);
  if (ZSTD_isError(size)) throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(size));
  compressed.resize(size);
  BinaryWriter container;
  container.write<std::uint64_t>(raw.size());
  container.writeBlob(compressed);
  return container.container(kReplayMagic, kReplayVersion);
}

ReplayEpisode decodeReplay(std::string bytes, const std::string& source) {
  // The container: magic, version, size and checksum (InputError naming the file when wrong).
  std::uint32_t version = 0;
  BinaryReader outer = BinaryReader::fromContainer(std::move(bytes), source, kReplayMagic, 1, kReplayVersion, &version);
  const auto rawSize = readField(source, "payload_size", [&] { return outer.read<std::uint64_t>(); });
  if (rawSize > kMaxPayloadBytes)
    throw InputError({source, 0, 0, "payload_size"}, "implausible size " + std::to_string(rawSize));
  const std::string compressed = readField(source, "payload", [&] { return outer.readString(); });

  // Decompress into exactly the announced size; anything else is corruption.
  const unsigned long long frameSize = ZSTD_getFrameContentSize(compressed.data(), compressed.size());
  if (frameSize == ZSTD_CONTENTSIZE_ERROR || frameSize == ZSTD_CONTENTSIZE_UNKNOWN || frameSize != rawSize)
    throw InputError({source, 0, 0, "payload"}, "not a valid zstd frame of the announced size");
  std::string raw(rawSize, '\0');
  const std::size_t got = ZSTD_decompress(raw.data(), raw.size(), compressed.data(), compressed.size());
  if (ZSTD_isError(got) || got != rawSize)
    throw InputError({source, 0, 0, "payload"}, std::string("cannot decompress: ") +
                                                    (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "size mismatch"));

  // The header, then the arrays, each checked against the header's dimensions.
  BinaryReader in(std::move(raw), source);
  ReplayEpisode e;
  e.header = readHeader(in, source);
  e.poses = readField(source, "poses", [&] { return in.readMatrix<Eigen::MatrixXf>(); });
  e.observations = readField(source, "observations", [&] { return in.readMatrix<Eigen::MatrixXf>(); });
  e.actions = readField(source, "actions", [&] { return in.readMatrix<Eigen::MatrixXf>(); });
  e.rewards = readField(source, "rewards", [&] { return in.readMatrix<Eigen::VectorXf>(-1, 1); });
  e.termValues = readField(source, "term_values", [&] { return in.readMatrix<Eigen::MatrixXd>(); });
  // Version 2 added the cameras' images; version 1 files have none.
  if (version >= 2) e.cameras = readField(source, "cameras", [&] { return readCameraTracks(in, e.steps()); });
  if (!in.atEnd())
    throw InputError({source, 0, 0, "payload"}, std::to_string(in.remaining()) + " unexpected bytes after the data");
  validateReplay(e, source);
  return e;
}

std::size_t writeReplayFile(const std::filesystem::path& path, const ReplayEpisode& episode) {
  const std::string bytes = encodeReplay(episode);
  writeFileAtomically(path, bytes);
  return bytes.size();
}

ReplayEpisode readReplayFile(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError({path.string()}, "no such file");
  std::string bytes;
  try {
    bytes = readWholeFile(path);
  } catch (const std::exception&) {
    throw InputError({path.string()}, "cannot read file");
  }
  return decodeReplay(std::move(bytes), path.string());
}

}  // namespace dojo::core
