// libFuzzer target: a sweep file (resources/sweeps/README.md), read and validated as
// `robodojo sweep FILE --dry-run` does (sim::readSweepFile, core::planSweep: the base config, both ends
// of every range, env and learners built at the lows and the highs), then its JSON spec.
#include "app/app_catalog.h"
#include "core/base/resource_dir.h"
#include "core/train/sweep_file.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto file = fuzz::writeScratchFile("sweep.yaml", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] {
    const core::SweepFile sweep = core::readSweepFile(file, core::resourceDir());
    const core::SweepPlan plan = core::planSweep(app::appCatalog(), sweep, core::resourceDir() / "configs");
    (void)core::sweepSpecJson(plan, "");
  });
  fuzz::requireNothingWritten({"sweep.yaml"});
  return 0;
}
