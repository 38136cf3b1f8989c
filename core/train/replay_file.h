#pragma once
// The replay file (.dreplay): one recorded episode, self-contained, versioned, checksummed and
// zstd-compressed. The format is described in core/train/README.md ("Replay files").

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/render_description.h"
#include "core/train/replay_camera.h"

namespace dojo::core {

/// The 8 magic bytes that open every replay file.
inline constexpr const char* kReplayMagic = "DOJOREPL";
/// The format version this build writes (and the newest it reads): 2 added the camera section;
/// version 1 files (no cameras) are still read.
inline constexpr std::uint32_t kReplayVersion = 2;
/// Floats per body and step in ReplayEpisode::poses: position x, y, z, then quaternion w, x, y, z.
inline constexpr int kReplayPoseFloats = 7;

/// Writes the first `bodies` poses of `snapshot` into `column` as kReplayPoseFloats floats each
/// (x, y, z, qw, qx, qy, qz); bodies the snapshot lacks are left as they are.
void packPoses(const PoseSnapshot& snapshot, int bodies, float* column);

/// Where a recorded episode came from.
enum class ReplaySource : std::uint8_t {
  /// A training episode (stochastic policy, training env).
  Training = 0,
  /// An evaluation episode (deterministic policy, evaluation env with trainer.eval_seed).
  Evaluation = 1,
};

/// One reward term of a recording: its key and label, and the weight in force when it was recorded.
struct ReplayTerm {
  /// The term's key (the YAML key under `reward:`).
  std::string key;
  /// Human label.
  std::string label;
  /// Weight in force at the episode's last step.
  double weight = 1.0;
};

/// Everything a replay says about its episode apart from the per-step arrays.
struct ReplayHeader {
  /// Scene registry id, such as "cartpole".
  std::string sceneId;
  /// Algorithm registry id, such as "ppo".
  std::string algorithmId;
  /// Name of the run folder the episode came from (empty when unknown).
  std::string runId;
  /// Behaviour name and index within the scene; the recorded agent's index within it.
  std::string behaviourName = "agent";
  int behaviour = 0;
  int agent = 0;
  /// Run step counter (env steps summed over agents) when the episode ended (or the evaluation ran).
  long long runStep = 0;
  /// 1-based episode index within the run (0 for evaluation episodes).
  long long episode = 0;
  /// The run's master seed (trainer.seed).
  std::uint64_t seed = 0;
  /// Training or evaluation.
  ReplaySource source = ReplaySource::Training;
  /// Why the recorder kept it ("best", "worst", "every", "latest", "eval"), comma-separated.
  std::string reasons;
  /// Seconds of simulated time per step (for real-time playback); > 0.
  double timeStepSeconds = 0.02;
  /// The episode return as the session logged it (Σ of the scene's unnormalized rewards).
  double recordedReturn = 0.0;
  /// Whether the episode ended by termination, by truncation (time limit), and reached success.
  bool terminated = false;
  bool truncated = false;
  bool success = false;
  /// True when observations are normalized (what the learner saw), false when raw.
  bool observationsNormalized = false;
  /// True when a reward weight was edited during the episode (then the weights are the final ones).
  bool weightsChanged = false;
  /// The scene's look, meshes included; bodies are indexed like the poses.
  RenderDescription render;
  /// Reward terms in the scene's order, with the weights used.
  std::vector<ReplayTerm> terms;
};

/// One recorded episode: the header plus one column per step t = 0..T−1 in every array. Column t
/// holds the state the action was chosen in (poses, observation), the action, and what the step
/// earned (reward and unweighted terms).
struct ReplayEpisode {
  ReplayHeader header;
  /// (kReplayPoseFloats · bodies) × T: every body's pose before the step.
  Eigen::MatrixXf poses;
  /// obsDim × T: the observation the action was chosen from.
  Eigen::MatrixXf observations;
  /// actionDim × T: the action taken (discrete actions as their index).
  Eigen::MatrixXf actions;
  /// T: the scene's unnormalized reward of the step (Σ weight · term).
  Eigen::VectorXf rewards;
  /// terms × T: unweighted reward term values of the step.
  Eigen::MatrixXd termValues;
  /// What the scene's cameras saw before each step (empty for scenes without cameras, version 1 files).
  std::vector<ReplayCameraTrack> cameras;

  /// Number of steps T.
  int steps() const { return static_cast<int>(rewards.size()); }
  /// Number of bodies per pose snapshot.
  int bodies() const { return static_cast<int>(poses.rows() / kReplayPoseFloats); }
  /// The poses of step `t` (0 ≤ t < steps()) as a snapshot for a viewport; reuses `out`'s storage.
  void poseSnapshot(int t, PoseSnapshot& out) const;
  /// Stores `snapshot` (one pose per body) as column `t` of `poses`.
  void setPoses(int t, const PoseSnapshot& snapshot);
  /// The camera images of step `t`, one frame per camera (none without cameras); reuses `out`.
  void cameraFrames(int t, std::vector<CameraFrame>& out) const;
};

/// Checks shapes and values (dimensions agree, finite time step, ...); throws InputError naming
/// `source` and the offending field.
void validateReplay(const ReplayEpisode& episode, const std::string& source);

/// The file's bytes: the DOJOREPL container (magic, version, size, checksum) around a
/// zstd-compressed payload. `compressionLevel` is zstd's (1..19).
std::string encodeReplay(const ReplayEpisode& episode, int compressionLevel = 3);
/// Parses encodeReplay's bytes; `source` names the file in errors. Throws InputError (file and
/// field) on a wrong magic, an unknown version, a checksum mismatch, a truncated or inconsistent payload.
ReplayEpisode decodeReplay(std::string bytes, const std::string& source);

/// Writes a replay file atomically (temp file, fsync, rename); returns the bytes written.
std::size_t writeReplayFile(const std::filesystem::path& path, const ReplayEpisode& episode);
/// Reads and validates a replay file; throws InputError naming the file on any problem.
ReplayEpisode readReplayFile(const std::filesystem::path& path);

}  // namespace dojo::core
