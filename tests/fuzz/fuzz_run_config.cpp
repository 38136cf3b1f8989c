// libFuzzer target: a run config YAML file and --set values, resolved as `robodojo train CONFIG
// --set ...` does (presets, ParamSpecs, the scene probe, the algorithm's space check).
// Input: the YAML document, optionally followed by a line "#--set" and one key=value per line.
#include <cstdio>
#include <cstdlib>

#include "app/app_catalog.h"
#include "core/base/resource_dir.h"
#include "core/train/run_config.h"
#include "tests/fuzz/fuzz_support/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dojo;
  const auto split = fuzz::splitAtMarker(fuzz::inputBytes(data, size), "#--set");
  const std::vector<std::string>& sets = split.second;
  const auto file = fuzz::writeScratchFile("run.yaml", split.first);
  fuzz::expectInputErrorOnly([&] {
    // The train command's sources: the file, each --set parsed as the CLI parses it, the presets.
    core::RunConfigSources sources;
    sources.file = file;
    for (const std::string& text : sets) sources.overrides.push_back(core::parseOverride(text, "--set"));
    sources.presetDir = core::resourceDir() / "configs";
    const core::RunConfig config = core::resolveRunConfig(app::appCatalog(), sources);

    // The resolved config is the run's config.yaml, and `robodojo train config.yaml` must resolve
    // it again to the same config: a refusal or a difference here is a finding, not bad input.
    const std::string stored = config.toYaml();
    core::RunConfigSources again;
    again.text = stored;
    again.textName = "config.yaml";
    try {
      const std::string restored = core::resolveRunConfig(app::appCatalog(), again).toYaml();
      if (restored != stored) {
        std::fprintf(stderr, "fuzz: config.yaml does not resolve to itself:\n%s\n---\n%s\n", stored.c_str(),
                     restored.c_str());
        std::abort();
      }
    } catch (const core::InputError& e) {
      std::fprintf(stderr, "fuzz: the resolved config.yaml is refused: %s\n%s\n", e.what(), stored.c_str());
      std::abort();
    }
  });
  fuzz::requireNothingWritten({"run.yaml"});
  return 0;
}
