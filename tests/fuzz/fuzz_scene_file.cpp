// libFuzzer target: a scene file (core/sim/README.md), loaded with sim::loadSceneFile and built
// into a world by the scene editor's check (sim::checkScene), robots from URDF files included.
// The file sits in scenes/ beside a link to resources/robots, as the shipped scene files do.
#include "core/base/resource_dir.h"
#include "core/sim/scene_checks.h"
#include "core/sim/scene_file.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  fuzz::linkIntoScratch("robots", core::resourceDir() / "robots");
  std::filesystem::create_directories(fuzz::scratchDir() / "scenes");
  const auto file = fuzz::writeScratchFile("scenes/scene.yaml", fuzz::inputBytes(data, size));
  fuzz::expectInputErrorOnly([&] {
    const sim::SceneDescription scene = sim::loadSceneFile(file);
    (void)sim::checkScene(scene);
  });
  fuzz::requireNothingWritten({"robots", "scenes"});
  return 0;
}
