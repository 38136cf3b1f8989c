#pragma once
// Helpers shared by the subcommands: resource lookup, flag parsing, terminal and time formatting.

#include <filesystem>
#include <string>
#include <vector>

namespace dojo::app {

/// The resources folder: $ROBODOJO_RESOURCE_DIR when set, else the source tree's resources/.
std::filesystem::path resourceDir();
/// The preset configs folder (<resources>/configs).
std::filesystem::path presetDir();
/// A folder (or folder-or-file) argument as typed: "RUN/" names the same run as "RUN" (shell
/// completion adds the slash); see core::folderPath. Every subcommand takes its folders through it.
std::filesystem::path folderArgument(const std::string& text);
/// Refuses (InputError naming `flag`) an output folder that exists, is not empty and holds none of
/// `markers`, the entries a folder of this command has: so a study or sweep never writes into a
/// folder that is not its own (`--out ..`).
void requireOwnFolder(const std::filesystem::path& folder, const std::vector<std::string>& markers,
                      const std::string& flag, const std::string& what);
/// Parses an integer flag value within [min, max]; throws core::InputError naming the flag.
long long parseIntegerFlag(const std::string& text, const std::string& flag, long long min, long long max);
/// True when standard output is an interactive terminal.
bool stdoutIsTerminal();
/// "1:02:03" or "2:03" for a duration in seconds; "?" when negative.
std::string formatDuration(double seconds);
/// The text on one line (stderr messages must be a single line): newlines become spaces, other
/// control characters \xHH, and the middle of a text longer than 2000 characters is left out.
std::string oneLine(const std::string& text);

}  // namespace dojo::app
