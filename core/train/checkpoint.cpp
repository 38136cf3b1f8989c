#include "core/train/checkpoint.h"

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"

namespace dojo::core {
namespace {

// Evaluations are stored as a presence flag then their fields.
void writeEval(BinaryWriter& out, const std::optional<EvalResult>& eval) {
  out.write<std::uint8_t>(eval.has_value());
  if (!eval) return;
  out.write(eval->step);
  out.write<std::int32_t>(eval->episodes);
  out.write(eval->meanReturn);
  out.write(eval->stdReturn);
  out.write(eval->meanLength);
  out.write<std::uint8_t>(eval->definesSuccess);
  out.write(eval->successRate);
}

std::optional<EvalResult> readEval(BinaryReader& in) {
  const auto has = in.read<std::uint8_t>();
  if (has > 1) in.corrupt("evaluation flag");
  if (!has) return std::nullopt;
  EvalResult eval;
  eval.step = in.read<long long>();
  eval.episodes = in.read<std::int32_t>();
  eval.meanReturn = in.read<double>();
  eval.stdReturn = in.read<double>();
  eval.meanLength = in.read<double>();
  eval.definesSuccess = in.read<std::uint8_t>() != 0;
  eval.successRate = in.read<double>();
  return eval;
}

}  // namespace

std::string encodeCheckpoint(const CheckpointData& data) {
  // Fields in a fixed order; learner and env states are nested payloads.
  BinaryWriter out;
  out.writeString(data.configYaml);
  out.write(data.envSteps);
  out.write(data.steps);
  out.write(data.episodes);
  out.write(data.updates);
  out.write(data.wallTime);
  out.write(data.rng.words);
  out.write(data.rng.spareNormal);
  out.write<std::uint8_t>(data.rng.hasSpareNormal);
  out.write(data.logLines);
  out.writeVector(data.recentReturns);
  writeEval(out, data.lastEval);
  writeEval(out, data.bestEval);
  out.write<std::uint64_t>(data.algorithmStates.size());
  for (const auto& state : data.algorithmStates) out.writeBlob(state);
  out.writeBlob(data.envState);
  out.writeBlob(data.curriculumState);
  return out.container(kCheckpointMagic, kCheckpointVersion);
}

void writeCheckpoint(const std::filesystem::path& path, const CheckpointData& data) {
  writeFileAtomically(path, encodeCheckpoint(data));
}

CheckpointData readCheckpoint(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError({path.string()}, "no such checkpoint file");
  std::uint32_t version = 0;
  BinaryReader in = BinaryReader::openContainer(path, kCheckpointMagic, 1, kCheckpointVersion, &version);
  // Read back in the order written, checking counts and flags for plausibility.
  CheckpointData data;
  data.configYaml = in.readString();
  data.envSteps = in.read<long long>();
  data.steps = in.read<long long>();
  data.episodes = in.read<long long>();
  data.updates = in.read<long long>();
  data.wallTime = in.read<double>();
  data.rng.words = in.read<decltype(data.rng.words)>();
  data.rng.spareNormal = in.read<double>();
  data.rng.hasSpareNormal = in.read<std::uint8_t>() != 0;
  data.logLines = in.read<LogLineCounts>();
  data.recentReturns = in.readVector<double>(100);
  data.lastEval = readEval(in);
  data.bestEval = readEval(in);
  const auto behaviours = in.read<std::uint64_t>();
  if (behaviours == 0 || behaviours > 1024) in.corrupt("behaviour count");
  for (std::uint64_t b = 0; b < behaviours; ++b) data.algorithmStates.push_back(in.readString());
  data.envState = in.readString();
  // Version 2 on: the curriculum state.
  if (version >= 2) data.curriculumState = in.readString();
  if (!in.atEnd()) in.corrupt("unexpected bytes after the end");
  if (data.steps < 0 || data.envSteps < 0 || data.episodes < 0 || data.updates < 0) in.corrupt("negative counter");
  return data;
}

std::pair<CheckpointData, std::filesystem::path> readNewestValidCheckpoint(const RunDirectory& run) {
  // Newest first; remember why each failed so the final error explains itself.
  std::string reasons;
  for (const auto& [step, path] : run.stepCheckpoints()) {
    try {
      return {readCheckpoint(path), path};
    } catch (const InputError& e) {
      reasons += (reasons.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (reasons.empty())
    throw InputError({run.checkpointsDir().string()}, "no checkpoint to resume from (no step_<N>.ckpt files)");
  throw InputError({run.checkpointsDir().string()}, "no valid checkpoint to resume from: " + reasons);
}

}  // namespace dojo::core
