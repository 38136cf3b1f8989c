#include "core/base/resource_dir.h"

#include <cstdlib>
#include <system_error>

namespace dojo::core {

std::filesystem::path resourceDir() {
  if (const char* dir = std::getenv("ROBODOJO_RESOURCE_DIR"); dir && *dir) return dir;
  return DOJO_RESOURCE_DIR;
}

std::filesystem::path resolveDataPath(const std::filesystem::path& path) {
  // Absolute, or found from where the user stands: take it as written.
  std::error_code error;
  if (path.empty() || path.is_absolute() || std::filesystem::exists(path, error)) return path;
  // Then from the project root and from the resources folder.
  const std::filesystem::path resources = resourceDir();
  for (const auto& base : {resources.parent_path(), resources}) {
    std::filesystem::path candidate = base / path;
    if (std::filesystem::exists(candidate, error)) return candidate;
  }
  return path;
}

}  // namespace dojo::core
