#pragma once
/// The `.toml` files directly in a folder, sorted by path: the scenario,
/// sweep and map folders of the main job and of `fivelink list`.
#include <filesystem>
#include <vector>

namespace fivelink::common {

/// Throws std::filesystem::filesystem_error when `dir` cannot be read.
std::vector<std::filesystem::path> tomlFilesIn(const std::filesystem::path& dir);

}  // namespace fivelink::common
