#pragma once
/// Scenarios with [[disturbance]] entries for the disturbance tests: the
/// committed nominal law (40) walk (4 kHz engine) with entries prepended.
#include <limits>
#include <string>

#include "harness/config/scenario.h"
#include "harness/harness_fixture.h"
#include "harness/run/session.h"

namespace fivelink::harness::test {

/// dehghani_nominal.toml with `entries` (TOML [[disturbance]] text) and
/// top-level `overrides` (dotted keys) applied.
inline Scenario nominalWith(const std::string& entries, const std::string& overrides = "",
                            const std::string& base = "scenarios/dehghani_nominal.toml") {
  std::ifstream in(sourcePath(base));
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  // The entries go before the first table header, after the top-level keys.
  const size_t at = body.find("\n[");
  body.insert(at + 1, entries + "\n");
  static int counter = 0;
  const std::string path = writeScenarioFile("disturbed_" + std::to_string(++counter) + ".toml", body);
  return loadWithOverrides(path, overrides);
}

/// The value `key` that disturbance `entry` reports in the run summary
/// ("applied" of summary.json), NaN if it reports no such key.
inline double appliedValue(const RunSummary& summary, size_t entry, const std::string& key) {
  for (const auto& [k, v] : summary.disturbances.at(entry).applied)
    if (k == key) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fivelink::harness::test
