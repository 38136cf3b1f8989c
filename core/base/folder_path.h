#pragma once
// Folder paths as users type them: shell completion adds a trailing slash ("runs/a/"), which must
// name the same folder as "runs/a" everywhere, including in filename() and in run ids.

#include <filesystem>

namespace dojo::core {

/// `path` without trailing separators ("runs/a/" and "runs/a//" → "runs/a"); the root "/" and an
/// empty path are returned unchanged. Nothing else is rewritten, so messages still show the path
/// as the user gave it.
std::filesystem::path folderPath(const std::filesystem::path& path);

}  // namespace dojo::core
