#pragma once
/// Helpers of the scenario-harness and walking tests: a per-process
/// scratch directory under /tmp that is deleted at exit, scenario files
/// written from strings, scenario loading with dotted-key overrides, and the
/// text of the ScenarioError a call throws.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "config/toml_reader.h"
#include "harness/config/scenario.h"
#include "harness/run/runner.h"

namespace fivelink::harness::test {

namespace fs = std::filesystem;

/// /tmp/fivelink_harness_test_<pid>: created on first use, removed (with
/// everything the tests wrote) when the process exits.
inline const fs::path& scratchRoot() {
  struct Root {
    fs::path path;
    Root() : path(fs::temp_directory_path() / ("fivelink_harness_test_" + std::to_string(::getpid()))) {
      fs::remove_all(path);
      fs::create_directories(path);
    }
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

/// A fresh (emptied) sub-directory of the scratch root.
inline fs::path scratchDir(const std::string& name) {
  const fs::path dir = scratchRoot() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Writes `text` to scratchRoot()/file and returns the path.
inline std::string writeScenarioFile(const std::string& file, const std::string& text) {
  const fs::path path = scratchRoot() / file;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  EXPECT_TRUE(out) << "cannot write " << path;
  return path.string();
}

/// Absolute path of a file in the source tree (e.g. "scenarios/x.toml").
inline std::string sourcePath(const std::string& rel) {
  return (fs::path(FIVELINK_TEST_SOURCE_DIR) / rel).string();
}

/// Reads a scenario file, applies dotted-key overrides with setKey (as a
/// sweep does), then parses and validates it. Overrides are given as a small
/// TOML document of dotted keys, e.g.
/// "stop.duration = 0.3\ncontroller.options.kind = 'equivalent'".
inline Scenario loadWithOverrides(const std::string& path, const std::string& overrides_toml) {
  toml::table table = readToml(path);
  const toml::table over =
      overrides_toml.empty() ? toml::table{} : config::parseTomlText(overrides_toml, "overrides");
  // Flatten the override document into (dotted key, leaf value) pairs.
  std::function<void(const toml::table&, const std::string&)> apply = [&](const toml::table& t,
                                                                         const std::string& prefix) {
    for (const auto& [k, v] : t) {
      const std::string key = prefix + std::string(k.str());
      if (const toml::table* sub = v.as_table()) apply(*sub, key + ".");
      else setKey(table, key, v);
    }
  };
  apply(over, "");
  return parseScenario(table, path);
}

/// The message of the ScenarioError `f` throws; records a test failure (and
/// returns "") when it throws nothing or another exception type.
inline std::string scenarioErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected ScenarioError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected ScenarioError, nothing was thrown";
  return "";
}

/// Runs without output files (the sweep path): fast, no disk.
inline RunResult runQuiet(const Scenario& s) {
  RunOptions o;
  o.quiet = true;
  o.plots = false;
  return runScenario(s, o);
}

}  // namespace fivelink::harness::test
