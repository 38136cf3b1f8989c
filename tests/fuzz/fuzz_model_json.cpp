// libFuzzer target: a JSON model file (core/train/README.md, "Model export") read as
// `robodojo eval --model FILE` does (core::readModelFile), then each behaviour's policy run once on
// an observation at the middle of its space, as the evaluator's first step would.
#include "tests/fuzz/fuzz_support/fuzz_input.h"
#include "tests/fuzz/fuzz_support/model_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto file = fuzz::writeScratchFile("model.json", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] { fuzz::loadAndRunModel(file); });
  fuzz::requireNothingWritten({"model.json"});
  return 0;
}
