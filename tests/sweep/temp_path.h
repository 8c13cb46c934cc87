#pragma once
// Per-process scratch paths: several build trees may run these tests at the
// same time on one machine (and ctest -j runs tests in parallel).
#include <unistd.h>

#include <filesystem>
#include <string>

namespace fivelink::testing {

/// temp/fivelink-sweep-tests-<pid>/name (the parent is created).
inline std::filesystem::path tempPath(const std::string& name) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("fivelink-sweep-tests-" + std::to_string(::getpid()));
  std::filesystem::create_directories(root);
  return root / name;
}

}  // namespace fivelink::testing
