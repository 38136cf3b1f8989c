#pragma once
// Setup steps of the bad-input corpus: inputs made at test time in a case's scratch folder
// (hostile YAML of many megabytes, binary garbage, real run folders and surgery on their files).
// tests/testdata/bad/README.md lists the generators and their words.

#include <filesystem>

#include "bad_input_manifest.h"

namespace dojo::cli_test {

/// Runs one step in `folder` (relative paths are resolved there); throws std::runtime_error for an
/// unknown generator, wrong words or a failed step.
void runSetupStep(const SetupStep& step, const std::filesystem::path& folder);

}  // namespace dojo::cli_test
