// libFuzzer target: an ONNX model file (our writer's graph shape, core/train/onnx_model_format.h)
// read as `robodojo eval --model FILE` does (core::readModelFile), then each behaviour's policy run
// once on an observation at the middle of its space.
#include "tests/fuzz/fuzz_support/fuzz_input.h"
#include "tests/fuzz/fuzz_support/model_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto file = fuzz::writeScratchFile("model.onnx", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] { fuzz::loadAndRunModel(file); });
  fuzz::requireNothingWritten({"model.onnx"});
  return 0;
}
