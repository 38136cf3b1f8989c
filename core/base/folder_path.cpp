#include "core/base/folder_path.h"

#include <string>

namespace dojo::core {

std::filesystem::path folderPath(const std::filesystem::path& path) {
  // Drop separators from the end, keeping at least one character (so "/" stays the root).
  std::string text = path.string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  return text;
}

}  // namespace dojo::core
