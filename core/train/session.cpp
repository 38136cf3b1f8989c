// Session: the training loop of one run on a worker thread.
//
// 1. Per env step: every behaviour's learner acts on its batch, the env steps (auto-resetting
//    finished agents), then every learner observes the outcome and updates when it wants to.
// 2. Finished episodes go to metrics.csv, updates to train.csv (lines from RunLogWriter); both
//    rows depend only on the seed, the config and the edits, never on timing (wall_time aside).
// 3. Evaluations run on a fresh env copy reset with trainer.eval_seed every time and use
//    predict(), so they never touch a training stream; an improvement writes best.ckpt.
// 4. At a step where several things are due the order is: progress, evaluation, checkpoint; so a
//    checkpoint's recorded log line counts include the evaluation of its own step.
// 5. Commands and edits are queued by callers and taken by the worker between env steps (the
//    safe point); Live edits apply at once, NextEpisode scene edits at each agent's next episode.
// 6. Recording (EpisodeRecorder): agent 0 of behaviour 0 is captured around every env step while a
//    record_* rule is on; its episodes are kept by rule when logged, the latest one is written
//    with each checkpoint, and with record_eval the first evaluation episode is replayed on an
//    identical fresh env and kept.
// 7. A resumed run rebuilds the env and learners from the checkpoint's config and loads their
//    states, so the rows it appends equal those of an uninterrupted run.
// 8. Curriculum (trainer.curriculum.enabled): every finished training episode of a behaviour that
//    defines success feeds its flag to the CurriculumSchedule, in behaviour then end order; a change
//    of λ (an advance or a live edit of curriculum.level) sets the scene parameters at the new λ,
//    which each agent takes at its next episode, and is a "curriculum" event. Evaluations build
//    their env at λ = 1 and feed nothing. λ and the window are saved in checkpoints.
// 9. A play session (Session::play) runs given policies that never learn through the same loop,
//    commands and callbacks, but writes no run folder: its logs, summary, checkpoints, evaluations
//    and lock are skipped, and replays are kept only in its recording folder when record_every_n is on.
#include "core/train/session.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/resource_dir.h"
#include "core/env/curriculum_param.h"
#include "core/env/vec_normalize.h"
#include "core/train/json_text.h"
#include "core/train/run_env.h"
#include "core/train/stored_config.h"

namespace dojo::core {
namespace {

// True when a counter moving from `before` to `after` passed a multiple of `every`.
bool crossed(long long before, long long after, long long every) {
  return every > 0 && before / every != after / every;
}

std::string evalJson(const std::optional<EvalResult>& eval) {
  if (!eval) return "null";
  JsonObject o;
  o.integer("step", eval->step).integer("episodes", eval->episodes).number("mean_return", eval->meanReturn);
  o.number("std_return", eval->stdReturn).number("mean_length", eval->meanLength);
  if (eval->definesSuccess) o.number("success_rate", eval->successRate);
  return o.str();
}

// The text of <runDir>/parent.json when it holds a JSON object (a fork), else empty.
std::string readParentJson(const std::filesystem::path& runDir) {
  std::ifstream in(runDir / "parent.json");
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  std::string json = text.str();
  while (!json.empty() && std::isspace(static_cast<unsigned char>(json.back()))) json.pop_back();
  return json.size() >= 2 && json.front() == '{' && json.back() == '}' ? json : std::string();
}

// The scene file a run's scene params name (`scene_file`), resolved and absolute; empty when none.
std::filesystem::path sceneFileOf(const RunConfig& config) {
  const ParamSpec* spec = config.scene.spec("scene_file");
  if (!spec || spec->type != ParamType::String) return {};
  const std::string file = std::get<std::string>(config.scene.value("scene_file"));
  if (file.empty()) return {};
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(resolveDataPath(file), error);
  return error ? std::filesystem::path(file) : absolute.lexically_normal();
}

}  // namespace

const char* runStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::Running:
      return "running";
    case RunStatus::Finished:
      return "finished";
    case RunStatus::Interrupted:
      return "interrupted";
    case RunStatus::Failed:
      return "failed";
  }
  return "?";
}

Session::Session(const Catalog& catalog, RunConfig config, const std::filesystem::path& runDir)
    : m_catalog(catalog), m_initialConfig(config), m_config(std::move(config)), m_run(runDir) {
  // Refuse a used folder before doing anything, then build (which validates) before creating files.
  RunDirectory::requireFreshFolder(runDir, "--out");
  m_rng.reseed(static_cast<std::uint64_t>(m_config.trainerConfig().seed));
  buildRun();
  m_env->reset(m_rng.next());
  m_recorder->markEpisodeStart();

  // The run folder: resolved config, log headers, first summary and the start event.
  m_run.create(m_logWriter->headers());
  writeFileAtomically(m_run.configPath(), m_config.toYaml());
  openTensorBoard(-1);
  // A scene built from a file keeps a copy of it, so the run folder alone reproduces the run.
  if (const auto sceneFile = sceneFileOf(m_config); !sceneFile.empty())
    writeFileAtomically(m_run.root() / "scene.yaml", readWholeFile(sceneFile));
  m_pendingConfig = m_config;
  m_startTime = std::chrono::steady_clock::now();
  emitEvent("start", {});
  writeSummary(RunStatus::Running);
  publishState();
}

Session::Session(ResumeTag, const Catalog& catalog, const CheckpointData& checkpoint,
                 const std::filesystem::path& checkpointPath, const std::filesystem::path& runDir,
                 const RunConfig& config)
    : m_catalog(catalog), m_initialConfig(config), m_config(config), m_run(runDir) {
  // Rebuild from the checkpoint's config (the scene at the stored λ), then overwrite every state.
  buildRun(checkpoint.curriculumState, checkpointPath.string());
  BinaryReader envState(checkpoint.envState, checkpointPath.string());
  m_env->load(envState);
  if (checkpoint.algorithmStates.size() != m_learners.size())
    throw InputError({checkpointPath.string()},
                     "checkpoint holds " + std::to_string(checkpoint.algorithmStates.size()) +
                         " learner states but the scene has " + std::to_string(m_learners.size()) + " behaviours");
  for (std::size_t b = 0; b < m_learners.size(); ++b) {
    BinaryReader learnerState(checkpoint.algorithmStates[b], checkpointPath.string());
    m_learners[b]->load(learnerState);
  }
  m_rng.setState(checkpoint.rng);
  m_envSteps = checkpoint.envSteps;
  m_steps = checkpoint.steps;
  m_episodes = checkpoint.episodes;
  m_updates = checkpoint.updates;
  m_recentReturns.assign(checkpoint.recentReturns.begin(), checkpoint.recentReturns.end());
  for (double r : m_recentReturns) m_recentReturnSum += r;
  m_lastEval = checkpoint.lastEval;
  m_bestEval = checkpoint.bestEval;
  m_wallTimeBase = checkpoint.wallTime;
  m_stepsAtStart = checkpoint.steps;
  m_startTime = std::chrono::steady_clock::now();
  m_pendingConfig = m_config;
  openTensorBoard(m_steps);
}

std::unique_ptr<Session> Session::play(const Catalog& catalog, RunConfig config,
                                       std::vector<std::unique_ptr<rl::Algorithm>> policies,
                                       const std::filesystem::path& recordDir) {
  return std::unique_ptr<Session>(new Session(PlayTag{}, catalog, std::move(config), std::move(policies), recordDir));
}

Session::Session(PlayTag, const Catalog& catalog, RunConfig config,
                 std::vector<std::unique_ptr<rl::Algorithm>> policies, const std::filesystem::path& recordDir)
    : m_catalog(catalog),
      m_config(std::move(config)),
      m_run(recordDir),
      m_playing(true),
      m_playPolicies(std::move(policies)) {
  // Nothing is due but stepping: no end, evaluation, checkpoint, TensorBoard file or curriculum,
  // and no replay until record_every_n is turned on.
  ParamSet& trainer = m_config.trainer;
  trainer.set("steps", 1000000000000LL);
  trainer.set("eval_every", 0LL);
  trainer.set("checkpoint_every", 0LL);
  trainer.set("tensorboard", false);
  trainer.set("curriculum.enabled", false);
  trainer.set("record_every_n", 0LL);
  for (const char* rule : {"record_best", "record_worst", "record_latest", "record_eval"}) trainer.set(rule, false);
  m_initialConfig = m_config;

  // The env and the given policies, reset from the seed as a new run would be; no file is written.
  m_rng.reseed(static_cast<std::uint64_t>(m_config.trainerConfig().seed));
  buildRun();
  m_env->reset(m_rng.next());
  m_recorder->markEpisodeStart();
  m_pendingConfig = m_config;
  m_startTime = std::chrono::steady_clock::now();
  emitEvent("start", {});
  publishState();
}

void Session::openTensorBoard(long long resumedAtStep) {
  // One new event file per session; a resume marks the checkpoint's step.
  if (!m_trainer.tensorboard) return;
  std::vector<std::string> names;
  for (const BehaviourInfo& b : m_behaviours) names.push_back(b.name);
  m_tensorboard = std::make_unique<TensorBoardWriter>(m_run.root(), m_logWriter->schema(), names, resumedAtStep);
}

std::unique_ptr<Session> Session::resumeRun(const Catalog& catalog, const std::filesystem::path& runDir,
                                            const std::vector<ConfigOverride>& overrides) {
  std::error_code error;
  if (!std::filesystem::is_directory(runDir, error))
    throw InputError({runDir.string(), 0, 0, "--resume"}, "no such run folder");
  // Own the run before touching it: a live holder is refused (InputError naming its pid and host),
  // a dead one's stale lock is taken over. A folder that cannot hold a lock file still resumes.
  std::unique_ptr<RunLock> lock;
  try {
    lock = std::make_unique<RunLock>(runDir);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error&) {
  }
  RunDirectory run(runDir);

  // Newest checkpoint first; one that cannot be read or loaded is skipped with its reason noted.
  std::unique_ptr<Session> session;
  std::filesystem::path used;
  CheckpointData data;
  std::string reasons;
  for (const auto& [step, path] : run.stepCheckpoints()) {
    RunConfig config;
    try {
      // A run that kept its scene file as scene.yaml is rebuilt from that copy.
      data = readCheckpoint(path);
      config = resolveStoredConfig(catalog, data, path);
    } catch (const InputError& e) {
      reasons += (reasons.empty() ? "" : "; ") + std::string(e.what());
      continue;
    }
    // Overrides are the user's input: their errors are reported, not skipped over.
    for (const auto& o : overrides) applyOverride(config, o);
    try {
      session.reset(new Session(ResumeTag{}, catalog, data, path, runDir, config));
      used = path;
      break;
    } catch (const InputError& e) {
      reasons += (reasons.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (!session) {
    if (reasons.empty())
      throw InputError({run.checkpointsDir().string(), 0, 0, "--resume"}, "no checkpoint to resume from");
    throw InputError({run.checkpointsDir().string(), 0, 0, "--resume"},
                     "no valid checkpoint to resume from: " + reasons);
  }

  // Forget the future the checkpoint does not know: newer checkpoints, temporaries, log lines.
  for (const auto& [step, path] : run.stepCheckpoints())
    if (step > data.steps) std::filesystem::remove(path, error);
  run.removeStaleTemporaries();
  session->m_run.reopen(data.logLines);
  session->m_runLock = std::move(lock);
  session->emitEvent("resume_from_checkpoint", [&](JsonObject& o) {
    o.string("checkpoint", std::filesystem::relative(used, runDir, error).string());
    // A stale lock (its process died, e.g. kill -9) that this resume took over.
    if (const auto& stale = session->staleLockTakenOver()) {
      JsonObject holder;
      holder.integer("pid", stale->pid).string("host", stale->host);
      o.raw("stale_lock", holder.str());
    }
  });
  session->writeSummary(RunStatus::Running);
  session->publishState();
  return session;
}

Session::~Session() {
  stop();
  if (m_worker.joinable()) m_worker.join();
}

void Session::buildRun(const std::string& curriculumState, const std::string& stateSource) {
  // Registry entries of the scene and the algorithm.
  m_trainer = m_config.trainerConfig();
  m_algorithmEntry = &m_catalog.algorithm(m_config.algorithmId, {"", 0, 0, "algorithm.id"});

  // The curriculum at its start level, or at the level a checkpoint stored.
  m_curriculum.reset();
  m_curriculumParams.clear();
  if (m_trainer.curriculum.enabled) {
    m_curriculum = std::make_unique<CurriculumSchedule>(m_trainer.curriculum);
    m_curriculumParams = m_catalog.scene(m_config.sceneId, {"", 0, 0, "scene.id"}).curriculum;
    if (!curriculumState.empty()) {
      BinaryReader in(curriculumState, stateSource);
      m_curriculum->load(in);
    }
  }

  // The training env (the scene at the curriculum's λ) and its evaluation twin (at λ = 1).
  m_env = makeRunEnv(m_catalog, configAtCurriculumLevel(m_catalog, m_config, m_curriculum ? m_curriculum->level() : 0));
  m_evaluator = std::make_unique<Evaluator>([this] { return makeEvaluationEnv(m_catalog, m_config); });

  // One learner per behaviour, seeded from a stream split off the session's (whose next value seeds the env).
  Rng seeds = m_rng.split();
  m_learners.clear();
  m_learnerPointers.clear();
  m_behaviours.clear();
  m_totalAgents = 0;
  if (m_playing && m_playPolicies.size() != static_cast<std::size_t>(m_env->numBehaviours()))
    throw InputError({"", 0, 0, "behaviours"}, std::to_string(m_playPolicies.size()) + " policies to play but scene '" +
                                                   m_config.sceneId + "' has " +
                                                   std::to_string(m_env->numBehaviours()) + " behaviours");
  for (int b = 0; b < m_env->numBehaviours(); ++b) {
    m_behaviours.push_back(m_env->behaviour(b));
    // A play session takes its given policy; a run creates a learner.
    if (m_playing)
      m_learners.push_back(std::move(m_playPolicies[static_cast<std::size_t>(b)]));
    else
      m_learners.push_back(m_algorithmEntry->create(m_config.algorithm, m_env->behaviour(b), seeds.next()));
    m_learnerPointers.push_back(m_learners.back().get());
    m_totalAgents += m_env->behaviour(b).numAgents;
  }
  if (m_curriculum && std::none_of(m_behaviours.begin(), m_behaviours.end(),
                                   [](const BehaviourInfo& info) { return info.definesSuccess; }))
    throw InputError({"", 0, 0, "trainer.curriculum.enabled"},
                     "scene '" + m_config.sceneId + "' reports no success, which the curriculum advances on");

  // The recorder, with the run's rules and reward weights (it reads back files a resumed run kept).
  EpisodeRecorder::RunInfo info;
  info.sceneId = m_config.sceneId;
  info.algorithmId = m_config.algorithmId;
  info.runId = m_run.root().filename().string();
  info.seed = static_cast<std::uint64_t>(m_trainer.seed);
  info.timeStepSeconds = sceneTimeStepSeconds(m_config.scene);
  info.observationsNormalized = m_trainer.normalizeObservation;
  m_recorder = std::make_unique<EpisodeRecorder>(replaysDir(), info, *m_env, 0);
  m_recorder->setRules(recordingRules());
  m_recorder->setWeights(recordedWeights());

  // The CSV logs' columns: the behaviours' reward terms and the learners' declared statistics.
  m_logWriter = std::make_unique<RunLogWriter>(
      RunLogSchema(m_behaviours, m_learners.front()->updateStatKeys(), m_curriculum != nullptr), m_config.algorithmId);
}

void Session::addCallback(SessionCallback* callback) {
  std::lock_guard lock(m_mutex);
  m_callbacks.push_back(callback);
}

void Session::start(bool paused) {
  std::lock_guard lock(m_mutex);
  if (m_started) return;
  m_started = true;
  m_running = !paused;
  m_state.phase = paused ? SessionState::Phase::Paused : SessionState::Phase::Running;
  // A resumed run holds its lock already; a new one takes it now (a folder that refuses it still
  // trains; a play session has no run to lock).
  try {
    if (!m_runLock && !m_playing) m_runLock = std::make_unique<RunLock>(m_run.root());
  } catch (const std::exception&) {
  }
  m_worker = std::thread([this] { workerMain(); });
}

void Session::pause() {
  std::lock_guard lock(m_mutex);
  m_commands.push_back({CommandKind::Pause});
  m_wake.notify_all();
}

void Session::resume() {
  std::lock_guard lock(m_mutex);
  m_commands.push_back({CommandKind::Resume});
  m_wake.notify_all();
}

void Session::step(long long envSteps) {
  std::lock_guard lock(m_mutex);
  m_commands.push_back({CommandKind::Step, std::max(1LL, envSteps)});
  m_wake.notify_all();
}

void Session::stepUpdate() {
  std::lock_guard lock(m_mutex);
  m_commands.push_back({CommandKind::StepUpdate});
  m_wake.notify_all();
}

void Session::stop() {
  std::lock_guard lock(m_mutex);
  m_stopRequested = true;
  m_wake.notify_all();
}

bool Session::waitFor(std::chrono::milliseconds timeout) {
  std::unique_lock lock(m_mutex);
  if (!m_started) return m_finished;
  return m_finishedSignal.wait_for(lock, timeout, [&] { return m_finished; });
}

void Session::wait() {
  std::unique_lock lock(m_mutex);
  if (!m_started) return;
  m_finishedSignal.wait(lock, [&] { return m_finished; });
}

RunConfig Session::currentConfig() const {
  std::lock_guard lock(m_mutex);
  return m_pendingConfig;
}

SessionState Session::state() const {
  std::lock_guard lock(m_mutex);
  return m_state;
}

void Session::submit(const std::string& section, const std::string& key, const std::string& valueText) {
  validateEdit(section, key, [&](ParamSet& set) { set.setFromText(key, valueText, {"", 0, 0, section + "." + key}); });
}

void Session::submitValue(const std::string& section, const std::string& key, const ParamValue& value) {
  validateEdit(section, key, [&](ParamSet& set) { set.set(key, value, {"", 0, 0, section + "." + key}); });
}

void Session::validateEdit(const std::string& section, const std::string& key,
                           const std::function<void(ParamSet&)>& set) {
  // Check against the config with every earlier edit applied, so edits queue consistently.
  std::lock_guard lock(m_mutex);
  const InputLocation where{"", 0, 0, section + "." + key};
  ParamSet& pending = m_pendingConfig.section(section, where);
  const ParamSpec* spec = pending.spec(key);
  if (!spec) throw InputError(where, "unknown parameter" + didYouMean(key, pending.keys()));
  if (spec->when == ApplyWhen::Restart)
    throw InputError(where, "is a restart parameter and cannot change during a run; start a new run with --set " +
                                section + "." + key + "=VALUE");
  if (m_finished) throw InputError(where, "the run has ended; edits are no longer applied");
  set(pending);  // validates; throws InputError without changing anything
  m_edits.push_back({section, key, pending.value(key)});
  m_wake.notify_all();
}

void Session::workerMain() {
  RunStatus status = RunStatus::Interrupted;
  std::string error;
  try {
    auto lastTick = std::chrono::steady_clock::now();
    for (;;) {
      // Wait for work, then take the queued commands and edits (the safe point).
      m_takenCommands.clear();
      m_takenEdits.clear();
      bool stopRequested = false;
      {
        std::unique_lock lock(m_mutex);
        m_wake.wait(lock, [&] { return m_running || m_stopRequested || !m_commands.empty() || !m_edits.empty(); });
        m_takenCommands.swap(m_commands);
        m_takenEdits.swap(m_edits);
        stopRequested = m_stopRequested;
      }
      const bool wasRunning = m_running;
      for (const Command& command : m_takenCommands) {
        // A diverged learner stays paused: only stop (and pause) still mean something.
        if (m_divergence && command.kind != CommandKind::Stop && command.kind != CommandKind::Pause) continue;
        switch (command.kind) {
          case CommandKind::Pause:
            if (m_running) emitEvent("pause", {});
            m_running = false;
            m_stepBudget = -1;
            m_untilUpdate = false;
            break;
          case CommandKind::Resume:
            if (!m_running || m_stepBudget >= 0 || m_untilUpdate) emitEvent("resume", {});
            m_running = true;
            m_stepBudget = -1;
            m_untilUpdate = false;
            break;
          case CommandKind::Step:
            m_running = true;
            m_stepBudget = command.count;
            m_untilUpdate = false;
            break;
          case CommandKind::StepUpdate:
            m_running = true;
            m_stepBudget = -1;
            m_untilUpdate = true;
            break;
          case CommandKind::Stop:
            stopRequested = true;
            break;
        }
      }
      applyEdits(m_takenEdits);
      if (stopRequested || m_steps >= m_trainer.steps) break;
      if (!m_running) {
        publishState();
        continue;
      }

      // One env step, timed for the speed estimate.
      const auto now = std::chrono::steady_clock::now();
      if (wasRunning) m_runningSeconds += std::chrono::duration<double>(now - lastTick).count();
      lastTick = now;
      stepOnce();
      if (m_stepBudget > 0 && --m_stepBudget == 0) m_running = false;
      if (m_untilUpdate && m_updatedThisStep) m_running = false;
      if (!m_running) {
        m_stepBudget = -1;
        m_untilUpdate = false;
      }
      publishState();
    }
    status = m_steps >= m_trainer.steps ? RunStatus::Finished : RunStatus::Interrupted;
  } catch (const std::exception& e) {
    status = RunStatus::Failed;
    error = e.what();
  }
  finish(status, error);
}

void Session::applyEdits(const std::vector<Edit>& edits) {
  for (const Edit& edit : edits) {
    // Swap the value in, then push it to whoever uses that section.
    ParamSet& set = m_config.section(edit.section);
    const ParamValue old = set.value(edit.key);
    set.set(edit.key, edit.value);
    if (edit.section == "algorithm") {
      for (auto& learner : m_learners) learner->setParams(m_config.algorithm);
    } else if (edit.section == "reward") {
      applyRewardWeights(*m_env, m_config.reward);
      m_recorder->setWeights(recordedWeights());
    } else if (edit.section == "scene") {
      m_env->setSceneParams(sceneParamsInForce());
    } else if (edit.section == "trainer") {
      m_trainer = m_config.trainerConfig();
      m_recorder->setRules(recordingRules());
      if (m_curriculum) m_curriculum->setRule(m_trainer.curriculum);
    }
    emitEvent("param", [&](JsonObject& o) {
      o.string("section", edit.section).string("key", edit.key);
      o.raw("old", jsonParamValue(old)).raw("new", jsonParamValue(edit.value));
    });
    // A live edit of curriculum.level sets λ itself.
    if (m_curriculum && edit.section == "trainer" && edit.key == "curriculum.level")
      applyCurriculumChange(m_curriculum->setLevel(m_trainer.curriculum.level), "edit");
  }
}

RecordingRules Session::recordingRules() const {
  RecordingRules rules;
  // A play session without a recording folder keeps nothing, whatever the rules say.
  if (m_playing && m_run.root().empty()) {
    rules.best = false;
    rules.latest = false;
    return rules;
  }
  rules.everyN = m_trainer.recordEveryN;
  rules.best = m_trainer.recordBest;
  rules.worst = m_trainer.recordWorst;
  rules.latest = m_trainer.recordLatest;
  rules.eval = m_trainer.recordEval;
  rules.budgetMb = m_trainer.replayBudgetMb;
  rules.cameras = m_trainer.recordCameras;
  return rules;
}

Eigen::VectorXd Session::recordedWeights() const {
  // The recorded behaviour's weights in its term order, as applyRewardWeights sets them.
  const auto& terms = m_env->behaviour(m_recorder->behaviour()).rewardTerms;
  Eigen::VectorXd weights(static_cast<Eigen::Index>(terms.size()));
  for (std::size_t k = 0; k < terms.size(); ++k)
    weights[static_cast<Eigen::Index>(k)] =
        m_config.reward.has(terms[k].key) ? m_config.reward.number(terms[k].key) : terms[k].defaultWeight;
  return weights;
}

rl::TrainingProgress Session::progress(int behaviour) const {
  // A behaviour's share of the run's steps is its share of the agents.
  const long long agents = m_env->behaviour(behaviour).numAgents;
  rl::TrainingProgress p;
  p.steps = m_envSteps * agents;
  p.totalSteps = std::max(1LL, m_trainer.steps * agents / std::max(1, m_totalAgents));
  return p;
}

bool Session::stepOnce() {
  // Act, step, observe, update: the loop every learner shares.
  m_updatedThisStep = false;
  const int behaviours = m_env->numBehaviours();
  for (int b = 0; b < behaviours; ++b) {
    AgentBatch& batch = m_env->batch(b);
    m_learners[static_cast<std::size_t>(b)]->act(batch.observations, batch.actions);
  }
  applyPush();
  m_recorder->beforeStep(*m_env);
  m_env->step();
  m_recorder->afterStep(*m_env);
  const long long before = m_steps;
  ++m_envSteps;
  m_steps += m_totalAgents;
  for (auto* callback : m_callbacks) callback->onStep(*m_env, m_steps);
  for (int b = 0; b < behaviours; ++b) {
    rl::Algorithm& learner = *m_learners[static_cast<std::size_t>(b)];
    const AgentBatch& batch = m_env->batch(b);
    const rl::TrainingProgress p = progress(b);
    learner.observe(batch, p);
    for (const EpisodeSummary& episode : batch.finishedEpisodes) {
      logEpisode(b, episode);
      if (!episode.simUnstable.empty()) logSimUnstable(b, episode);
    }
    if (!learner.wantsUpdate()) continue;
    UpdateRecord record;
    record.stats = learner.update(p);
    ++m_updates;
    m_updatedThisStep = true;
    // A learner that averages its reports (log_interval) returns nothing between them: no row.
    if (record.stats.empty()) continue;
    record.step = m_steps;
    record.update = m_updates;
    record.behaviour = b;
    record.behaviourName = m_env->behaviour(b).name;
    record.wallTime = wallTime();
    m_run.append(RunLog::Train, m_logWriter->updateRow(record));
    if (m_tensorboard) m_tensorboard->update(record);
    for (auto* callback : m_callbacks) callback->onUpdate(record);
    guardUpdate(b, record.stats);
  }
  // A diverged learner is paused here: nothing more is evaluated or checkpointed.
  if (m_divergence) return m_updatedThisStep;

  // What is due at this step: progress, then evaluation, then a checkpoint.
  if (crossed(before, m_steps, m_trainer.logEvery)) {
    publishState();
    const SessionState snapshot = state();
    for (auto* callback : m_callbacks) callback->onProgress(snapshot);
  }
  if (crossed(before, m_steps, m_trainer.evalEvery)) runEvaluation();
  if (crossed(before, m_steps, m_trainer.checkpointEvery)) writePeriodicCheckpoint();
  return m_updatedThisStep;
}

void Session::logEpisode(int behaviour, const EpisodeSummary& summary) {
  EpisodeRecord record;
  record.step = m_steps;
  record.episode = ++m_episodes;
  record.behaviour = behaviour;
  record.behaviourName = m_env->behaviour(behaviour).name;
  record.summary = summary;
  record.wallTime = wallTime();
  // The curriculum counts the episode's success (behaviours that define success only).
  if (m_curriculum) {
    if (m_env->behaviour(behaviour).definesSuccess)
      if (const auto change = m_curriculum->addEpisode(summary.success)) applyCurriculumChange(*change, "advance");
    record.curriculumLevel = m_curriculum->level();
  }
  m_recentReturns.push_back(summary.episodeReturn);
  m_recentReturnSum += summary.episodeReturn;
  if (m_recentReturns.size() > 100) {
    m_recentReturnSum -= m_recentReturns.front();
    m_recentReturns.pop_front();
  }

  // One metrics.csv row (none while playing); term columns this behaviour lacks stay empty.
  if (!m_playing) m_run.append(RunLog::Metrics, m_logWriter->episodeRow(record));
  if (m_tensorboard) m_tensorboard->episode(record);
  m_recorder->episodeFinished(record);
  for (auto* callback : m_callbacks) callback->onEpisode(record);
}

ParamSet Session::sceneParamsInForce() const {
  return m_curriculum ? sceneParamsAtLevel(m_config.scene, m_curriculumParams, m_curriculum->level()) : m_config.scene;
}

void Session::applyCurriculumChange(const CurriculumChange& change, const char* reason) {
  // The agents take the new level's parameters at their next episode; the change is an event.
  m_env->setSceneParams(sceneParamsInForce());
  emitEvent("curriculum", [&](JsonObject& o) {
    o.string("reason", reason).integer("episode", m_episodes);
    o.number("old", change.oldLevel).number("new", change.newLevel);
    o.number("success_rate", change.successRate).integer("window_episodes", change.windowEpisodes);
  });
}

void Session::runEvaluation() {
  // Evaluate to the end even when a stop is pending, so a resumed run never lacks this row.
  EvalResult result = m_evaluator->evaluate(m_learnerPointers, m_trainer.evalEpisodes,
                                            static_cast<std::uint64_t>(m_trainer.evalSeed), m_env.get());
  result.step = m_steps;
  m_run.append(RunLog::Eval, m_logWriter->evalRow(result));
  if (m_tensorboard) m_tensorboard->evaluation(result);
  if (m_recorder->rules().eval) recordEvaluationEpisode();

  // Remember it, and keep the state that produced the best evaluation so far (isBetterEvaluation).
  const bool best = isBetterEvaluation(result, m_bestEval);
  m_lastEval = result;
  if (best) m_bestEval = result;
  for (auto* callback : m_callbacks) callback->onEvaluation(result, best);
  if (best && !refuseNonFiniteCheckpoint()) {
    m_run.sync();
    writeCheckpoint(m_run.bestCheckpointPath(), checkpointData());
    for (auto* callback : m_callbacks) callback->onCheckpoint(m_run.bestCheckpointPath().string(), m_steps);
  }
  writeSummary(RunStatus::Running);
}

void Session::recordEvaluationEpisode() {
  // The evaluation's first episode of agent 0, played again on an identical fresh env: same
  // config, same frozen normalizer statistics, same seed, the same deterministic policy.
  const std::unique_ptr<AgentBatchEnv> env = makeEvaluationEnv(m_catalog, m_config);
  if (VecNormalize* normalizer = findNormalizer(*env)) {
    normalizer->setTraining(false);
    if (VecNormalize* source = findNormalizer(*m_env))
      for (int b = 0; b < env->numBehaviours(); ++b) normalizer->setStatistics(b, source->statistics(b));
  }
  env->reset(static_cast<std::uint64_t>(m_trainer.evalSeed));
  EpisodeCapture& capture = m_recorder->evalCapture();
  capture.clear();
  const int recorded = m_recorder->behaviour();
  constexpr long long kMaxSteps = 10'000'000;
  for (long long t = 0; t < kMaxSteps; ++t) {
    for (int b = 0; b < env->numBehaviours(); ++b) {
      AgentBatch& batch = env->batch(b);
      m_learners[static_cast<std::size_t>(b)]->predict(batch.observations, batch.actions);
    }
    capture.beforeStep(*env, recorded, 0);
    env->step();
    capture.afterStep(*env, recorded, 0);
    for (const EpisodeSummary& episode : env->batch(recorded).finishedEpisodes)
      if (episode.agent == 0) {
        m_recorder->keepEvaluation(m_steps, episode);
        return;
      }
  }
}

CheckpointData Session::checkpointData() const {
  CheckpointData data;
  data.configYaml = m_config.toYaml();
  data.envSteps = m_envSteps;
  data.steps = m_steps;
  data.episodes = m_episodes;
  data.updates = m_updates;
  data.wallTime = wallTime();
  data.rng = m_rng.state();
  data.logLines = m_run.lineCounts();
  data.recentReturns.assign(m_recentReturns.begin(), m_recentReturns.end());
  data.lastEval = m_lastEval;
  data.bestEval = m_bestEval;
  for (const auto& learner : m_learners) {
    BinaryWriter out;
    learner->save(out);
    data.algorithmStates.push_back(out.bytes());
  }
  BinaryWriter envOut;
  m_env->save(envOut);
  data.envState = envOut.bytes();
  if (m_curriculum) {
    BinaryWriter curriculumOut;
    m_curriculum->save(curriculumOut);
    data.curriculumState = curriculumOut.bytes();
  }
  return data;
}

void Session::writePeriodicCheckpoint() {
  // A play session has no checkpoints: only its recordings reach the disk.
  if (m_playing) {
    m_recorder->flush();
    return;
  }
  // Never a checkpoint with non-finite weights (the guard pauses the learner instead).
  if (refuseNonFiniteCheckpoint()) return;
  // The latest episode's replay, then the logs, reach the disk before the checkpoint.
  m_recorder->flush();
  m_run.sync();
  const auto path = m_run.stepCheckpointPath(m_steps);
  writeCheckpoint(path, checkpointData());
  m_run.pruneCheckpoints(m_trainer.keepCheckpoints);
  writeSummary(RunStatus::Running);
  for (auto* callback : m_callbacks) callback->onCheckpoint(path.string(), m_steps);
}

void Session::finish(RunStatus status, std::string error) {
  // The closing event first (so a resume keeps it), then the final checkpoint and summary.
  try {
    if (m_divergence) {
      // Diverged: the error event is written; no checkpoint of the non-finite state.
      if (m_push) finishPush();
      if (status != RunStatus::Failed) error = m_divergence->message();
      status = RunStatus::Failed;
    } else if (status == RunStatus::Failed) {
      emitEvent("error", [&](JsonObject& o) { o.string("message", error); });
    } else {
      // Rewritten even when this step has one already, so its line counts include the closing event.
      if (m_push) finishPush();
      emitEvent(status == RunStatus::Finished ? "finish" : "stop", {});
      writePeriodicCheckpoint();
    }
    writeSummary(status, error);
  } catch (const std::exception& e) {
    status = RunStatus::Failed;
    try {
      writeSummary(status, e.what());
    } catch (const std::exception&) {
    }
  }
  publishState();
  SessionState final;
  {
    std::lock_guard lock(m_mutex);
    m_state.phase = SessionState::Phase::Finished;
    m_state.status = status;
    if (status == RunStatus::Failed) m_state.error = error;
    final = m_state;
  }
  for (auto* callback : m_callbacks) callback->onFinished(final);
  m_runLock.reset();
  std::lock_guard lock(m_mutex);
  m_finished = true;
  m_finishedSignal.notify_all();
}

void Session::publishState() {
  std::lock_guard lock(m_mutex);
  if (m_state.phase != SessionState::Phase::Finished)
    m_state.phase = !m_started  ? SessionState::Phase::Idle
                    : m_running ? SessionState::Phase::Running
                                : SessionState::Phase::Paused;
  m_state.steps = m_steps;
  m_state.totalSteps = m_trainer.steps;
  m_state.episodes = m_episodes;
  m_state.updates = m_updates;
  m_state.wallTime = wallTime();
  m_state.stepsPerSecond =
      m_runningSeconds > 0.0 ? static_cast<double>(m_steps - m_stepsAtStart) / m_runningSeconds : 0.0;
  m_state.etaSeconds = m_state.stepsPerSecond > 0.0
                           ? static_cast<double>(std::max(0LL, m_trainer.steps - m_steps)) / m_state.stepsPerSecond
                           : -1.0;
  m_state.recentEpisodes = static_cast<int>(m_recentReturns.size());
  m_state.meanReturn = m_recentReturns.empty() ? 0.0 : m_recentReturnSum / static_cast<double>(m_recentReturns.size());
  m_state.curriculumEnabled = m_curriculum != nullptr;
  m_state.curriculumLevel = m_curriculum ? m_curriculum->level() : 0.0;
  if (m_divergence && !m_state.diverged) {
    m_state.diverged = true;
    m_state.divergedStatistic = m_divergence->statistic;
    m_state.divergenceMessage = m_divergence->message();
    m_state.lastGoodCheckpoint = m_divergence->lastGoodCheckpoint;
  }
}

void Session::writeSummary(RunStatus status, const std::string& error) {
  if (m_playing) return;
  JsonObject o;
  o.string("status", runStatusName(status)).string("scene", m_config.sceneId).string("algorithm", m_config.algorithmId);
  // steps run and requested; a run ends at the first multiple of steps_per_env_step ≥ total_steps.
  o.integer("steps", m_steps).integer("total_steps", m_trainer.steps);
  o.integer("steps_per_env_step", m_totalAgents).integer("episodes", m_episodes);
  o.integer("updates", m_updates).number("wall_time", std::round(wallTime() * 1000.0) / 1000.0);
  double sum = 0.0;
  for (double r : m_recentReturns) sum += r;
  o.raw("final_mean_return",
        m_recentReturns.empty() ? "null" : jsonNumber(sum / static_cast<double>(m_recentReturns.size())));
  o.integer("final_mean_return_episodes", static_cast<long long>(m_recentReturns.size()));
  o.raw("last_eval", evalJson(m_lastEval)).raw("best_eval", evalJson(m_bestEval));
  if (m_curriculum) o.number("curriculum_level", m_curriculum->level());
  const auto checkpoints = m_run.stepCheckpoints();
  o.raw("latest_checkpoint",
        checkpoints.empty() ? "null" : jsonString("checkpoints/" + checkpoints.front().second.filename().string()));
  if (status == RunStatus::Failed) o.string("error", error);
  if (m_divergence) {
    JsonObject d;
    d.string("statistic", m_divergence->statistic).string("value", m_divergence->valueText());
    d.string("behaviour", m_divergence->behaviourName).integer("step", m_divergence->step);
    d.integer("update", m_divergence->update);
    d.raw("last_good_checkpoint",
          m_divergence->lastGoodCheckpoint.empty() ? "null" : jsonString(m_divergence->lastGoodCheckpoint));
    o.raw("divergence", d.str());
  }
  // The scene file the run is built from (a resumed run: its scene.yaml copy).
  if (const auto sceneFile = sceneFileOf(m_config); !sceneFile.empty()) o.string("scene_file", sceneFile.string());
  // A forked run names its parent (parent.json, written by forkRun) in its summary too.
  if (const std::string parent = readParentJson(m_run.root()); !parent.empty()) o.raw("parent", parent);
  writeFileAtomically(m_run.summaryPath(), o.str() + "\n");
}

void Session::emitEvent(const std::string& type, const std::function<void(JsonObject&)>& fields) {
  JsonObject o;
  o.integer("step", m_steps).string("type", type);
  if (fields) fields(o);
  o.number("wall_time", std::round(wallTime() * 1000.0) / 1000.0);
  SessionEvent event{m_steps, type, o.str()};
  if (!m_playing) m_run.append(RunLog::Events, event.json);
  if (m_tensorboard) m_tensorboard->event(m_steps, type, event.json);
  for (auto* callback : m_callbacks) callback->onEvent(event);
}

double Session::wallTime() const {
  return m_wallTimeBase + std::chrono::duration<double>(std::chrono::steady_clock::now() - m_startTime).count();
}

}  // namespace dojo::core
