#pragma once
// Helpers the libFuzzer targets share: the input as a file in a scratch folder, containers sealed
// with a correct checksum, and the one exception a loader may throw.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/input_error.h"

namespace dojo::fuzz {

/// The fuzzer's bytes as a string.
std::string inputBytes(const std::uint8_t* data, std::size_t size);

/// This process's scratch folder (created on first use, removed at exit). It is not the working
/// directory: libFuzzer reads its corpus and writes its findings by the paths it was given.
const std::filesystem::path& scratchDir();

/// Writes `bytes` to `name` in the scratch folder (a plain write: the loaders read whole files)
/// and returns its path.
std::filesystem::path writeScratchFile(const std::string& name, std::string_view bytes);

/// Makes `link` in the scratch folder a symbolic link to `target` (e.g. a URDF's meshes/ folder).
void linkIntoScratch(const std::string& link, const std::filesystem::path& target);

/// Aborts (a finding) when the scratch folder holds anything but `allowed`: loading a file must
/// never write one.
void requireNothingWritten(const std::vector<std::string>& allowed);

/// The input of a container target is a u32 version followed by the payload; this wraps it as a
/// container file (magic, version, size, FNV-1a checksum, payload) so the fuzzer reaches the payload
/// parser instead of the checksum test. Inputs shorter than 4 bytes give version 0.
std::string sealContainer(std::string_view magic8, std::string_view versionAndPayload);

/// Splits an input into a document and the lines after a line that is exactly `marker` (e.g. the
/// --set values after "#--set"); without the marker all of it is the document.
std::pair<std::string, std::vector<std::string>> splitAtMarker(const std::string& input, const std::string& marker);

/// Runs a loader on one input. Bad input must end in `core::InputError`; any other exception
/// propagates, and libFuzzer reports the abort as a finding.
template <class Load>
void expectInputErrorOnly(Load&& load) {
  try {
    load();
  } catch (const core::InputError&) {
    // The documented outcome for a bad file.
  }
}

}  // namespace dojo::fuzz
