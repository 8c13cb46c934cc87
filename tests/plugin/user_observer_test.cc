// The user's own observer of peak_hip_observer.cc (the example of
// docs/extending.md), linked into the extra-type test build only: a walking
// run on the engine writes its block into summary.json and its entries into
// schema.json, and the block agrees with the run's trace.csv; a run it does
// not apply to has no block; it stays out of the built-ins.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "harness/harness_fixture.h"
#include "harness/metrics/observer_registry.h"
#include "harness/output/summary_json.h"
#include "studies/catalog.h"

namespace fivelink::harness::test {
namespace {

constexpr const char* kName = "peak_hip_height";

nlohmann::json readJson(const fs::path& p) {
  nlohmann::json j;
  std::ifstream(p) >> j;
  return j;
}

/// trace.csv as columns of numbers, by header name.
std::map<std::string, std::vector<double>> readTrace(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) names.push_back(c);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    size_t i = 0;
    for (std::string cell; std::getline(row, cell, ','); ++i) cols[names.at(i)].push_back(std::stod(cell));
    EXPECT_EQ(i, names.size()) << line;
  }
  return cols;
}

TEST(UserObserver, IsRegisteredAsAUserObserverFromItsOwnFile) {
  const auto it = observerRegistry().find(kName);
  ASSERT_NE(it, observerRegistry().end());
  EXPECT_FALSE(it->second.builtin);
  EXPECT_EQ(it->second.source_file, "peak_hip_observer.cc");
  EXPECT_THAT(builtinObserverNames(), ::testing::Not(::testing::Contains(kName)));
  // After the built-ins in the registry's order (schema.json's order).
  const std::vector<const ObserverType*> order = observerTypesInOrder();
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order.back()->name, kName);
}

TEST(UserObserver, IsListedAsUserButLeftOutOfTheGeneratedPage) {
  bool listed = false;
  for (const CatalogEntry& e : catalogEntries(CatalogKind::kObservers)) {
    if (e.name != kName) continue;
    listed = true;
    EXPECT_FALSE(e.builtin);
    EXPECT_EQ(e.source, "user (peak_hip_observer.cc)");
  }
  EXPECT_TRUE(listed);
  EXPECT_THAT(catalogMarkdown(CatalogKind::kObservers), ::testing::Not(::testing::HasSubstr(kName)));
  EXPECT_THAT(catalogMarkdown(CatalogKind::kObservers), ::testing::HasSubstr("force_engine_vs_analytic"));
}

// record.trace_every = 1: one trace row per engine step plus the start, so
// the peak the observer saw is the largest hip_y of the trace (printed with
// 9 significant digits: agreement to 1e-8 relative), at the row of its time.
TEST(UserObserver, AWalkingRunWritesItsBlockAndSchemaEntriesAndTheBlockMatchesTheTrace) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/dehghani_pd_walk.toml"),
                                       "stop.max_steps = 3\nrecord.trace_every = 1\n");
  const fs::path dir = scratchDir("user_observer_walk");
  RunOptions o;
  o.out_dir = dir.string();
  o.plots = false;
  o.quiet = true;
  const RunResult r = runScenario(s, o);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.error << r.fall_detail;
  ASSERT_EQ(r.steps, 3);

  const nlohmann::json summary = readJson(dir / "summary.json");
  ASSERT_TRUE(summary["metrics"].contains(kName)) << summary["metrics"].dump();
  const nlohmann::json& b = summary["metrics"][kName];
  const auto trace = readTrace(dir / "trace.csv");
  const std::vector<double>& hip = trace.at("hip_y");
  const std::vector<double>& t = trace.at("t");
  const std::vector<double>& stance = trace.at("stance");
  ASSERT_EQ(hip.size(), static_cast<size_t>(r.engine_steps) + 1);
  const double peak = *std::max_element(hip.begin(), hip.end());
  EXPECT_NEAR(b["max_m"].get<double>(), peak, 1e-8 * std::abs(peak));
  const auto at = std::find_if(t.begin(), t.end(), [&](double x) { return std::abs(x - b["t_s"].get<double>()) < 1e-9; });
  ASSERT_NE(at, t.end()) << "no trace row at t_s = " << b["t_s"];
  EXPECT_NEAR(hip[at - t.begin()], peak, 1e-8 * std::abs(peak));
  EXPECT_EQ(b["steps_seen"].get<long>(), r.engine_steps);
  // The touchdowns: the summary's count and the stance changes of the trace.
  long changes = 0;
  for (size_t i = 1; i < stance.size(); ++i) changes += stance[i] != stance[i - 1];
  EXPECT_EQ(b["touchdowns"].get<long>(), r.steps);
  EXPECT_EQ(changes, r.steps);

  // schema.json: the four entries with their units, after every built-in entry.
  const nlohmann::json schema = readJson(dir / "schema.json");
  std::map<std::string, std::string> unit;
  for (const auto& e : schema["summary"]) unit[e["key"].get<std::string>()] = e["unit"].get<std::string>();
  EXPECT_EQ(unit.at("metrics.peak_hip_height.max_m"), "m");
  EXPECT_EQ(unit.at("metrics.peak_hip_height.t_s"), "s");
  EXPECT_EQ(unit.at("metrics.peak_hip_height.steps_seen"), "");
  EXPECT_EQ(unit.at("metrics.peak_hip_height.touchdowns"), "");
}

TEST(UserObserver, ARunItDoesNotApplyToHasNoBlock) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/baseline_muwu_stand.toml"), "stop.duration = 0.02\n");
  const RunResult r = runQuiet(s);
  EXPECT_FALSE(r.walking);
  EXPECT_FALSE(r.metrics.contains(kName));
  EXPECT_EQ(findBlock(r.observed, kName), nullptr);
}

TEST(UserObserver, ALeafItDoesNotDeclareIsRefusedWhenTheSummaryIsWritten) {
  RunSummary r;
  ObserverBlock b;
  b.name = kName;
  b.add("max_m", 1.0).add("maxm", 2.0);
  r.observed.push_back(b);
  try {
    metricsJson(r);
    ADD_FAILURE() << "an undeclared leaf was written";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("peak_hip_observer.cc: observer 'peak_hip_height' writes leaf 'maxm'"));
  }
}

}  // namespace
}  // namespace fivelink::harness::test
