#pragma once
// The model targets' shared step: read a model file and run each behaviour's policy once.

#include <filesystem>

namespace dojo::fuzz {

/// core::readModelFile, then per behaviour core::requireModelFits against its own spaces and one
/// ModelPolicy::predict on an observation inside the observation space (finite bounds: the middle;
/// infinite: 0). Throws core::InputError for a bad file, as the loader does.
void loadAndRunModel(const std::filesystem::path& file);

}  // namespace dojo::fuzz
