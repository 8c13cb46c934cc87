#include "common/toml_files.h"

#include <algorithm>

namespace fivelink::common {

std::vector<std::filesystem::path> tomlFilesIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace fivelink::common
