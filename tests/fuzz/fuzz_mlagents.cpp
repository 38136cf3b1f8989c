// libFuzzer target: an ML-Agents trainer config, imported as `robodojo train --mlagents-config FILE
// --scene S` does (core::resolveMlAgentsRunConfig), then the mapping table it prints.
// Input: the YAML; a first line "#scene=<id>" picks the scene (default cartpole).
#include "app/app_catalog.h"
#include "core/base/resource_dir.h"
#include "core/train/mlagents_config.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const std::string input = fuzz::inputBytes(data, size);
  std::string scene = "cartpole";
  if (input.rfind("#scene=", 0) == 0) scene = input.substr(7, input.find('\n') - 7);
  const auto file = fuzz::writeScratchFile("trainer.yaml", input);
  fuzz::expectInputErrorOnly([&] {
    core::RunConfigSources sources;
    sources.sceneId = scene;
    sources.presetDir = core::resourceDir() / "configs";
    core::MlAgentsImportOptions options;
    // Odd sizes take the listing of unsupported keys, even ones the refusal.
    options.ignoreUnsupported = size % 2 == 1;
    core::MlAgentsImport import;
    (void)core::resolveMlAgentsRunConfig(app::appCatalog(), sources, file, options, import);
    (void)core::formatMlAgentsMapping(import);
  });
  fuzz::requireNothingWritten({"trainer.yaml"});
  return 0;
}
