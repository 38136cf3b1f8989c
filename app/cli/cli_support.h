#pragma once
// Helpers shared by the subcommands: resource lookup, flag parsing, terminal and time formatting.

#include <filesystem>
#include <string>

namespace dojo::app {

/// The resources folder: $ROBODOJO_RESOURCE_DIR when set, else the source tree's resources/.
std::filesystem::path resourceDir();
/// The preset configs folder (<resources>/configs).
std::filesystem::path presetDir();
/// A folder (or folder-or-file) argument as typed: "RUN/" names the same run as "RUN" (shell
/// completion adds the slash); see core::folderPath. Every subcommand takes its folders through it.
std::filesystem::path folderArgument(const std::string& text);
/// Parses an integer flag value within [min, max]; throws core::InputError naming the flag.
long long parseIntegerFlag(const std::string& text, const std::string& flag, long long min, long long max);
/// True when standard output is an interactive terminal.
bool stdoutIsTerminal();
/// "1:02:03" or "2:03" for a duration in seconds; "?" when negative.
std::string formatDuration(double seconds);
/// The text on one line: newlines become spaces (stderr messages must be a single line).
std::string oneLine(std::string text);

}  // namespace dojo::app
