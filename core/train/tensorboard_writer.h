#pragma once
// TensorBoard event log of a run (trainer.tensorboard): events.out.tfevents.<time>.<host> in the run
// folder with the episode returns and lengths, reward terms, learner statistics, evaluations and
// events (live edits as text), TFRecord-framed and flushed at each metric row.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/train/run_log_schema.h"
#include "core/train/session_callback.h"

namespace dojo::core {

/// Appends Event records to one new events file per session (fresh or resumed).
class TensorBoardWriter {
 public:
  /// Creates events.out.tfevents.<unix seconds>.<host> (with ".<n>" when that name exists) in `runDir`
  /// and writes its file_version event. `behaviourNames` gives tag suffixes ("/<name>") when there are
  /// several. `resumedAtStep` ≥ 0 marks a resume: a SessionLog START at that step + 1 makes TensorBoard
  /// drop what earlier files logged after the checkpoint. Throws InputError when the file cannot be made.
  TensorBoardWriter(const std::filesystem::path& runDir, RunLogSchema schema, std::vector<std::string> behaviourNames,
                    long long resumedAtStep = -1);

  /// rollout/ep_return, rollout/ep_length, [rollout/success], reward/<term> of one finished episode; flushed.
  void episode(const EpisodeRecord& record);
  /// The learner's train/<name> statistics of one update; flushed.
  void update(const UpdateRecord& record);
  /// eval/mean_return, eval/std_return, eval/mean_length, [eval/success_rate]; flushed.
  void evaluation(const EvalResult& result);
  /// A run event (start, param, pause, …) as a text summary under events/<type>; flushed.
  void event(long long step, const std::string& type, const std::string& json);

  /// The file being written.
  const std::filesystem::path& path() const { return m_path; }

 private:
  void write(const std::string& eventBytes);
  std::string suffix(int behaviour) const;

  RunLogSchema m_schema;
  std::vector<std::string> m_behaviourNames;
  std::filesystem::path m_path;
  std::ofstream m_out;
};

}  // namespace dojo::core
