// libFuzzer target: a study file (core/train/README.md, "Studies"), read and planned as
// `robodojo study FILE --dry-run` does: every cell's config resolved against the ParamSpecs, without
// building each cell's env and learners (the dry run's build check is the run config target's job).
#include "app/app_catalog.h"
#include "core/base/resource_dir.h"
#include "core/train/study_file.h"
#include "core/train/study_plan.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto file = fuzz::writeScratchFile("study.yaml", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] {
    const core::StudyFile study = core::readStudyFile(file, core::resourceDir());
    core::StudyPlanOptions options;
    options.presetDir = core::resourceDir() / "configs";
    options.buildCheck = false;
    (void)core::planStudy(app::appCatalog(), study, options);
  });
  fuzz::requireNothingWritten({"study.yaml"});
  return 0;
}
