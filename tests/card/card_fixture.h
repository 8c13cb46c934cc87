#pragma once
/// Helpers of the card tests: the source tree, a scratch folder removed at
/// exit, a reduced card of law (40) on dehghani.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "card/card.h"

namespace fivelink::card::test {

namespace fs = std::filesystem;

inline std::string sourcePath(const std::string& rel) { return (fs::path(FIVELINK_TEST_SOURCE_DIR) / rel).string(); }

/// /tmp/fivelink_card_test_<pid>/<name>, fresh; the root goes at exit.
inline fs::path scratchDir(const std::string& name) {
  struct Root {
    fs::path path = fs::temp_directory_path() / ("fivelink_card_test_" + std::to_string(::getpid()));
    Root() { fs::create_directories(path); }
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Root root;
  const fs::path dir = root.path / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Options of a card of law (40) on dehghani_nominal.
inline CardOptions lawCard(const std::vector<std::string>& families, std::vector<std::pair<std::string, std::string>> sets,
                           const std::string& out) {
  CardOptions o;
  o.scenario = sourcePath("scenarios/dehghani_nominal.toml");
  o.families = families;
  o.sets = std::move(sets);
  o.jobs = 2;
  o.out_dir = out;
  o.plot = false;
  return o;
}

}  // namespace fivelink::card::test
