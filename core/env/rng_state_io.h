#pragma once
// Writing and reading an Rng's full state inside env snapshots and learner states.

#include "core/base/binary_io.h"
#include "core/base/rng.h"

namespace dojo::core {

/// Appends the generator's complete state (words, spare normal and its flag) field by field.
inline void writeRngState(BinaryWriter& out, const Rng& rng) {
  const Rng::State state = rng.state();
  for (std::uint64_t word : state.words) out.write<std::uint64_t>(word);
  out.write<double>(state.spareNormal);
  out.write<std::uint8_t>(state.hasSpareNormal ? 1 : 0);
}

/// Reads writeRngState() into `rng`; a malformed state throws InputError.
inline void readRngState(BinaryReader& in, Rng& rng) {
  Rng::State state;
  for (std::uint64_t& word : state.words) word = in.read<std::uint64_t>();
  state.spareNormal = in.read<double>();
  const auto flag = in.read<std::uint8_t>();
  if (flag > 1) in.corrupt("random state flag");
  state.hasSpareNormal = flag == 1;
  // xoshiro256** must never be all zero.
  if ((state.words[0] | state.words[1] | state.words[2] | state.words[3]) == 0) in.corrupt("random state");
  rng.setState(state);
}

}  // namespace dojo::core
