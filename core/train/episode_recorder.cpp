// EpisodeRecorder: which episodes become replay files, and which files the budget removes.
//
// 1. While any rule is on, every step of agent 0 of the recorded behaviour is captured into
//    preallocated column buffers: poses and observation before the step, the action, then the
//    raw reward and unweighted terms after it. Capturing starts only at an episode start.
// 2. When that agent's episode is logged, the rules decide: best (return above every earlier
//    kept-as-best one), worst (below every earlier one), every (the run's episode counter passed
//    a multiple of N since the agent's previous episode). Kept episodes are written at once.
// 3. The latest episode stays in memory (buffers swapped, not copied) and is written only at
//    flush() — checkpoints and the end of the run — so short episodes never cost a file each.
// 4. Encoding runs on the training thread (cheap); writing with fsync, deleting and index lines
//    run in order on a background writer, so training never waits for the disk. flush() waits.
// 5. Budget: after each write, while the folder exceeds it, the least valuable unprotected file
//    goes: first every-N and evaluation files, then superseded best/worst/latest ones, oldest
//    first within each tier. The current best, worst, latest and newest evaluation are protected.
#include "core/train/episode_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/train/json_text.h"

namespace dojo::core {
namespace {

std::string joinReasons(const std::vector<std::string>& reasons) {
  std::string out;
  for (const auto& r : reasons) out += (out.empty() ? "" : ",") + r;
  return out;
}

std::vector<std::string> splitReasons(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    if (end > begin) out.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

bool has(const std::vector<std::string>& reasons, const char* reason) {
  return std::find(reasons.begin(), reasons.end(), reason) != reasons.end();
}

std::string episodeFileName(long long episode, const std::string& reason) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "ep%06lld_%s.dreplay", episode, reason.c_str());
  return buffer;
}

std::string evalFileName(long long step) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "eval_step%010lld.dreplay", step);
  return buffer;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// EpisodeCapture

void EpisodeCapture::configure(int bodies, int observationSize, int actionSize, int termCount, int initialSteps) {
  const int columns = std::max(1, initialSteps);
  m_poses.setZero(bodies * kReplayPoseFloats, columns);
  m_observations.setZero(observationSize, columns);
  m_actions.setZero(actionSize, columns);
  m_rewards.setZero(columns);
  m_terms.setZero(termCount, columns);
  m_snapshot.poses.reserve(static_cast<std::size_t>(bodies));
  m_steps = 0;
}

void EpisodeCapture::grow() {
  // Doubling: an episode longer than any before costs O(log T) reallocations, once.
  const Eigen::Index columns = std::max<Eigen::Index>(1, m_rewards.size()) * 2;
  m_poses.conservativeResize(Eigen::NoChange, columns);
  m_observations.conservativeResize(Eigen::NoChange, columns);
  m_actions.conservativeResize(Eigen::NoChange, columns);
  m_rewards.conservativeResize(columns);
  m_terms.conservativeResize(Eigen::NoChange, columns);
  for (ReplayCameraTrack& track : m_cameras) track.reserveSteps(static_cast<int>(columns));
}

void EpisodeCapture::beforeStep(AgentBatchEnv& env, int behaviour, int agent) {
  if (m_steps >= m_rewards.size()) grow();
  // Poses of every body, flattened into this step's column.
  env.poses(m_snapshot);
  const int bodies = static_cast<int>(m_poses.rows() / kReplayPoseFloats);
  packPoses(m_snapshot, bodies, m_poses.col(m_steps).data());
  // The observation the action was chosen from, and the action.
  const AgentBatch& batch = env.batch(behaviour);
  m_observations.col(m_steps) = batch.observations.col(agent);
  m_actions.col(m_steps) = batch.actions.col(agent);
  if (m_captureCameras) captureCameras(env);
}

void EpisodeCapture::captureCameras(const AgentBatchEnv& env) {
  // What the cameras saw when the action was chosen; the tracks are laid out again only when the
  // cameras change (a new scene), so a steady run copies into storage it already has.
  env.cameraFrames(m_frames);
  if (m_frames.empty() && m_cameras.empty()) return;
  bool same = m_frames.size() == m_cameras.size();
  for (std::size_t c = 0; same && c < m_frames.size(); ++c) same = m_cameras[c].matches(m_frames[c]);
  if (!same) {
    m_cameras.clear();
    for (const CameraFrame& frame : m_frames) {
      m_cameras.push_back(ReplayCameraTrack::layoutOf(frame));
      m_cameras.back().reserveSteps(static_cast<int>(m_rewards.size()));
    }
  }
  for (std::size_t c = 0; c < m_frames.size(); ++c) m_cameras[c].store(m_steps, m_frames[c]);
}

void EpisodeCapture::afterStep(AgentBatchEnv& env, int behaviour, int agent) {
  const AgentBatch& batch = env.batch(behaviour);
  m_rewards[m_steps] = batch.rawRewards[agent];
  m_terms.col(m_steps) = batch.rewardTerms.col(agent);
  ++m_steps;
}

void EpisodeCapture::copyTo(ReplayEpisode& episode) const {
  episode.poses = m_poses.leftCols(m_steps);
  episode.observations = m_observations.leftCols(m_steps);
  episode.actions = m_actions.leftCols(m_steps);
  episode.rewards = m_rewards.head(m_steps);
  episode.termValues = m_terms.leftCols(m_steps);
  // Only the cameras seen at every step of the episode, trimmed to its steps.
  episode.cameras.clear();
  for (const ReplayCameraTrack& track : m_cameras) {
    if (track.steps < m_steps) continue;
    ReplayCameraTrack& kept = episode.cameras.emplace_back();
    kept.name = track.name;
    kept.width = track.width;
    kept.height = track.height;
    kept.nearPlane = track.nearPlane;
    kept.farPlane = track.farPlane;
    kept.hasRgb = track.hasRgb;
    kept.hasMask = track.hasMask;
    kept.steps = m_steps;
    const auto n = static_cast<std::ptrdiff_t>(track.pixels()) * m_steps;
    kept.depth.assign(track.depth.begin(), track.depth.begin() + n);
    if (kept.hasRgb) kept.rgb.assign(track.rgb.begin(), track.rgb.begin() + 3 * n);
    if (kept.hasMask) kept.mask.assign(track.mask.begin(), track.mask.begin() + n);
  }
}

void EpisodeCapture::swap(EpisodeCapture& other) noexcept {
  m_poses.swap(other.m_poses);
  m_observations.swap(other.m_observations);
  m_actions.swap(other.m_actions);
  m_rewards.swap(other.m_rewards);
  m_terms.swap(other.m_terms);
  std::swap(m_steps, other.m_steps);
  std::swap(m_captureCameras, other.m_captureCameras);
  m_cameras.swap(other.m_cameras);
}

// ---------------------------------------------------------------------------------------------
// EpisodeRecorder

EpisodeRecorder::EpisodeRecorder(std::filesystem::path replaysDir, RunInfo info, AgentBatchEnv& env, int behaviour)
    : m_folder(std::move(replaysDir)), m_info(std::move(info)), m_behaviour(behaviour) {
  // What every replay carries: the look, the terms and their default weights.
  m_render = env.renderDescription();
  const BehaviourInfo& b = env.behaviour(behaviour);
  m_terms = b.rewardTerms;
  m_weights.resize(static_cast<Eigen::Index>(m_terms.size()));
  for (std::size_t k = 0; k < m_terms.size(); ++k) m_weights[static_cast<Eigen::Index>(k)] = m_terms[k].defaultWeight;

  // Three captures of the same shape: training, latest (swapped with training), evaluation.
  const int bodies = static_cast<int>(m_render.bodies.size());
  const int obs = static_cast<int>(env.batch(behaviour).observations.rows());
  const int act = static_cast<int>(env.batch(behaviour).actions.rows());
  const int terms = static_cast<int>(m_terms.size());
  for (EpisodeCapture* c : {&m_capture, &m_latest, &m_evalCapture}) c->configure(bodies, obs, act, terms);
  loadExisting();
}

void EpisodeRecorder::setRules(const RecordingRules& rules) {
  m_rules = rules;
  for (EpisodeCapture* c : {&m_capture, &m_latest, &m_evalCapture}) c->setCaptureCameras(rules.cameras);
  // Turned off: drop the partial episode so a later start is clean.
  if (!m_rules.any()) {
    m_capturing = false;
    m_ended = false;
  }
  if (!m_rules.latest) m_hasLatest = false;
  enforceBudget();
}

void EpisodeRecorder::setWeights(const Eigen::VectorXd& weights) {
  if (weights.size() != m_weights.size()) return;
  if (weights != m_weights) m_weightsChanged = true;
  m_weights = weights;
}

void EpisodeRecorder::beforeStep(AgentBatchEnv& env) {
  if (!active()) return;
  // A new episode of the agent starts a fresh capture.
  if (m_atEpisodeStart) {
    m_capture.clear();
    m_capturing = true;
    m_ended = false;
    m_weightsChanged = false;
    m_atEpisodeStart = false;
  }
  if (m_capturing) m_capture.beforeStep(env, m_behaviour, 0);
}

void EpisodeRecorder::afterStep(AgentBatchEnv& env) {
  // Episode ends are tracked even while off, so a rule turned on starts at a real episode start.
  const AgentBatch& batch = env.batch(m_behaviour);
  const bool done = batch.terminated[0] != 0 || batch.truncated[0] != 0;
  if (m_capturing) {
    m_capture.afterStep(env, m_behaviour, 0);
    if (done) {
      m_ended = true;
      m_capturing = false;
    }
  }
  if (done) m_atEpisodeStart = true;
}

ReplayHeader EpisodeRecorder::headerFor(ReplaySource source, long long episode, long long step,
                                        const EpisodeSummary& summary, const std::vector<std::string>& reasons,
                                        const Eigen::VectorXd& weights, bool weightsChanged) const {
  ReplayHeader h;
  h.sceneId = m_info.sceneId;
  h.algorithmId = m_info.algorithmId;
  h.runId = m_info.runId;
  h.seed = m_info.seed;
  h.timeStepSeconds = m_info.timeStepSeconds;
  h.observationsNormalized = m_info.observationsNormalized;
  h.behaviour = m_behaviour;
  h.agent = 0;
  h.source = source;
  h.episode = episode;
  h.runStep = step;
  h.reasons = joinReasons(reasons);
  h.recordedReturn = summary.episodeReturn;
  h.truncated = summary.truncated;
  h.terminated = !summary.truncated;
  h.success = summary.success;
  h.weightsChanged = weightsChanged;
  h.render = m_render;
  for (std::size_t k = 0; k < m_terms.size(); ++k)
    h.terms.push_back({m_terms[k].key, m_terms[k].label, weights[static_cast<Eigen::Index>(k)]});
  return h;
}

void EpisodeRecorder::episodeFinished(const EpisodeRecord& record) {
  if (record.behaviour != m_behaviour || record.summary.agent != 0 || !m_ended) return;
  m_ended = false;
  const double ret = record.summary.episodeReturn;

  // Which rules want this episode.
  std::vector<std::string> reasons;
  if (m_rules.best && (!m_bestReturn || ret > *m_bestReturn)) reasons.push_back("best");
  if (m_rules.worst && (!m_worstReturn || ret < *m_worstReturn)) reasons.push_back("worst");
  if (m_rules.everyN > 0 && record.episode / m_rules.everyN != m_lastEpisode / m_rules.everyN)
    reasons.push_back("every");
  m_lastEpisode = record.episode;

  // Kept: written now, and the best/worst roles move to it.
  std::string written;
  if (!reasons.empty()) {
    written = episodeFileName(record.episode, reasons.front());
    write(m_capture,
          headerFor(ReplaySource::Training, record.episode, record.step, record.summary, reasons, m_weights,
                    m_weightsChanged),
          written, reasons);
    if (has(reasons, "best")) {
      m_bestReturn = ret;
      m_bestFile = written;
    }
    if (has(reasons, "worst")) {
      m_worstReturn = ret;
      m_worstFile = written;
    }
    enforceBudget();
  }

  // The latest episode waits in memory for the next flush.
  if (m_rules.latest) {
    m_latest.swap(m_capture);
    m_pendingLatest.episode = record.episode;
    m_pendingLatest.step = record.step;
    m_pendingLatest.summary = record.summary;
    m_pendingLatest.reasons = reasons;
    m_pendingLatest.weights = m_weights;
    m_pendingLatest.weightsChanged = m_weightsChanged;
    m_hasLatest = true;
    m_latestFile = written;
  }
}

void EpisodeRecorder::flush() {
  if (!m_rules.latest || !m_hasLatest) {
    m_writer.drain();
    return;
  }
  // Already on disk for another reason: that file takes the latest role; else write it now.
  if (!m_latestFile.empty()) {
    for (auto& f : m_files)
      if (f.name == m_latestFile && !has(f.reasons, "latest")) f.reasons.push_back("latest");
    setLatestOnDisk(m_latestFile);
  } else {
    const PendingLatest& p = m_pendingLatest;
    std::vector<std::string> reasons = p.reasons;
    reasons.push_back("latest");
    const std::string name = episodeFileName(p.episode, "latest");
    write(m_latest,
          headerFor(ReplaySource::Training, p.episode, p.step, p.summary, reasons, p.weights, p.weightsChanged), name,
          {"latest"});
    setLatestOnDisk(name);
  }
  m_hasLatest = false;
  enforceBudget();
  m_writer.drain();
}

void EpisodeRecorder::setLatestOnDisk(const std::string& name) {
  // The previous latest loses the role; a file kept only for it goes at once.
  const std::string previous = m_latestOnDisk;
  m_latestOnDisk = name;
  if (previous.empty() || previous == name) return;
  for (std::size_t i = 0; i < m_files.size(); ++i) {
    if (m_files[i].name != previous) continue;
    auto& reasons = m_files[i].reasons;
    reasons.erase(std::remove(reasons.begin(), reasons.end(), std::string("latest")), reasons.end());
    if (reasons.empty()) remove(i);
    break;
  }
}

void EpisodeRecorder::keepEvaluation(long long step, const EpisodeSummary& summary) {
  if (!m_rules.eval || m_evalCapture.steps() == 0) return;
  const std::string name = evalFileName(step);
  // Evaluation episodes are played with the weights now in force.
  write(m_evalCapture, headerFor(ReplaySource::Evaluation, 0, step, summary, {"eval"}, m_weights, false), name,
        {"eval"});
  m_latestEvalFile = name;
  enforceBudget();
}

void EpisodeRecorder::write(const EpisodeCapture& capture, const ReplayHeader& header, const std::string& name,
                            const std::vector<std::string>& reasons) {
  // Encode here, write atomically in the background, then track the file and log it in the index.
  m_episode.header = header;
  capture.copyTo(m_episode);
  std::filesystem::create_directories(m_folder);
  std::string encoded = encodeReplay(m_episode);
  const std::size_t bytes = encoded.size();
  m_writer.writeFile(m_folder / name, std::move(encoded));
  ReplayFileInfo info{
      name, reasons, header.source, header.episode, header.runStep, header.recordedReturn, capture.steps(), bytes};
  auto it = std::find_if(m_files.begin(), m_files.end(), [&](const ReplayFileInfo& f) { return f.name == name; });
  if (it != m_files.end())
    *it = info;
  else
    m_files.push_back(info);
  JsonObject o;
  o.string("file", name).string("reasons", header.reasons);
  o.string("source", header.source == ReplaySource::Training ? "training" : "evaluation");
  o.integer("episode", header.episode).integer("step", header.runStep).number("return", header.recordedReturn);
  o.integer("length", capture.steps()).integer("bytes", static_cast<long long>(bytes));
  appendIndex(o.str());
}

void EpisodeRecorder::remove(std::size_t index) {
  m_writer.removeFile(m_folder / m_files[index].name);
  JsonObject o;
  o.string("file", m_files[index].name).boolean("deleted", true);
  appendIndex(o.str());
  m_files.erase(m_files.begin() + static_cast<std::ptrdiff_t>(index));
}

bool EpisodeRecorder::isProtected(const ReplayFileInfo& file) const {
  return file.name == m_bestFile || file.name == m_worstFile || file.name == m_latestOnDisk ||
         file.name == m_latestEvalFile || file.name == m_latestFile;
}

void EpisodeRecorder::enforceBudget() {
  const auto limit = static_cast<std::size_t>(std::max(0.0, m_rules.budgetMb) * 1024.0 * 1024.0);
  std::size_t total = 0;
  for (const auto& f : m_files) total += f.bytes;
  while (total > limit) {
    // Tier 0: kept only as every-N or evaluation samples; tier 1: superseded best/worst/latest.
    auto tier = [](const ReplayFileInfo& f) {
      return has(f.reasons, "best") || has(f.reasons, "worst") || has(f.reasons, "latest") ? 1 : 0;
    };
    std::optional<std::size_t> victim;
    for (std::size_t i = 0; i < m_files.size(); ++i) {
      if (isProtected(m_files[i])) continue;
      if (!victim || std::make_pair(tier(m_files[i]), m_files[i].step) <
                         std::make_pair(tier(m_files[*victim]), m_files[*victim].step))
        victim = i;
    }
    if (!victim) break;  // only protected files left: they stay even over budget
    total -= m_files[*victim].bytes;
    remove(*victim);
  }
}

void EpisodeRecorder::appendIndex(const std::string& line) { m_writer.appendLine(m_folder / "index.jsonl", line); }

void EpisodeRecorder::loadExisting() {
  // A resumed run: read every replay back so the protected roles and thresholds carry over.
  std::error_code error;
  if (!std::filesystem::is_directory(m_folder, error)) return;
  for (const auto& entry : std::filesystem::directory_iterator(m_folder, error)) {
    if (entry.path().extension() != ".dreplay") continue;
    try {
      const ReplayEpisode e = readReplayFile(entry.path());
      ReplayFileInfo info{entry.path().filename().string(),
                          splitReasons(e.header.reasons),
                          e.header.source,
                          e.header.episode,
                          e.header.runStep,
                          e.header.recordedReturn,
                          e.steps(),
                          static_cast<std::size_t>(std::filesystem::file_size(entry.path(), error))};
      m_files.push_back(std::move(info));
    } catch (const std::exception&) {
      // Unreadable: neither counted nor deleted; the user may want to look at it.
    }
  }
  std::sort(m_files.begin(), m_files.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  for (const auto& f : m_files) {
    if (f.source == ReplaySource::Evaluation) {
      m_latestEvalFile = f.name;
      continue;
    }
    m_lastEpisode = std::max(m_lastEpisode, f.episode);
    if (has(f.reasons, "best") && (!m_bestReturn || f.episodeReturn > *m_bestReturn)) {
      m_bestReturn = f.episodeReturn;
      m_bestFile = f.name;
    }
    if (has(f.reasons, "worst") && (!m_worstReturn || f.episodeReturn < *m_worstReturn)) {
      m_worstReturn = f.episodeReturn;
      m_worstFile = f.name;
    }
    if (has(f.reasons, "latest")) m_latestOnDisk = f.name;
  }
}

double sceneTimeStepSeconds(const ParamSet& sceneParams) {
  for (const char* key : {"dt", "tau", "time_step", "timestep"}) {
    if (!sceneParams.has(key)) continue;
    try {
      const double seconds = sceneParams.number(key);
      if (std::isfinite(seconds) && seconds > 0.0) return seconds;
    } catch (const std::exception&) {
    }
  }
  return 0.02;
}

}  // namespace dojo::core
