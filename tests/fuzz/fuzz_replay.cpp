// libFuzzer target: a replay file read as `robodojo replay FILE --rescore` does
// (core::readReplayFile, then core::rescoreEpisode with every stored term's weight changed).
// Input: a u32 version and the *decompressed* DOJOREPL payload (header, then the arrays); the target
// compresses it with zstd and seals the container with the true size and checksum, so the fuzzer
// works on the fields rather than on the compressed stream.
#include <zstd.h>

#include <map>

#include "core/base/binary_io.h"
#include "core/train/replay_file.h"
#include "core/train/replay_rescore.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const std::string input = fuzz::inputBytes(data, size);
  const std::string versionBytes = input.substr(0, std::min<std::size_t>(4, input.size()));
  const std::string raw = input.size() > 4 ? input.substr(4) : std::string();

  // The outer payload as encodeReplay writes it: the raw size, then the zstd frame as a string.
  std::string compressed(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t packed = ZSTD_compress(compressed.data(), compressed.size(), raw.data(), raw.size(), 1);
  if (ZSTD_isError(packed)) std::abort();
  compressed.resize(packed);
  core::BinaryWriter outer;
  outer.write<std::uint64_t>(raw.size());
  outer.writeString(compressed);
  const auto file =
      fuzz::writeScratchFile("episode.dreplay", fuzz::sealContainer(core::kReplayMagic, versionBytes + outer.bytes()));

  fuzz::expectInputErrorOnly([&] {
    const core::ReplayEpisode episode = core::readReplayFile(file);
    std::map<std::string, double> changes;
    for (const auto& term : episode.header.terms) changes[term.key] = 2.0;
    (void)core::rescoreEpisode(episode, changes);
  });
  fuzz::requireNothingWritten({"episode.dreplay"});
  return 0;
}
