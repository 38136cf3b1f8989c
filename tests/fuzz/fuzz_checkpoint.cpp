// libFuzzer target: a checkpoint file restored as `robodojo eval CHECKPOINT` does
// (core::restoreCheckpoint: the container, its stored config, the env and each learner's state).
// Input: a u32 version and the DOJOCKPT payload; the target seals it with a correct checksum so the
// fuzzer reaches the fields (a checksum only guards against accidents, not a crafted file).
#include "app/app_catalog.h"
#include "core/train/checkpoint.h"
#include "core/train/restored_run.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto file =
      fuzz::writeScratchFile("step_1.ckpt", fuzz::sealContainer(core::kCheckpointMagic, fuzz::inputBytes(data, size)));
  fuzz::expectInputErrorOnly([&] { (void)core::restoreCheckpoint(app::appCatalog(), file); });
  fuzz::requireNothingWritten({"step_1.ckpt"});
  return 0;
}
