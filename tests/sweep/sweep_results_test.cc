// results.csv writing/parsing, metric flattening, percentiles and summaries.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sweep/temp_path.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "harness/sweep/stats.h"
#include "harness/sweep/sweep_results.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

TEST(Stats, PercentilesInterpolateLinearlyBetweenRanks) {
  const std::vector<double> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  // rank = p/100·(n − 1): p5 → 0.5 → 1.5; p50 → 5 → 6; p95 → 9.5 → 10.5.
  EXPECT_DOUBLE_EQ(percentileSorted(v, 5), 1.5);
  EXPECT_DOUBLE_EQ(percentileSorted(v, 50), 6.0);
  EXPECT_DOUBLE_EQ(percentileSorted(v, 95), 10.5);
  EXPECT_DOUBLE_EQ(percentileSorted(v, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentileSorted(v, 100), 11.0);
  EXPECT_THROW(percentileSorted({}, 50), std::invalid_argument);
  EXPECT_THROW(percentileSorted(v, 101), std::invalid_argument);

  const Percentiles p = describe({3.0, NAN, 1.0, INFINITY, 2.0});
  EXPECT_EQ(p.count, 3u);  // non-finite values are skipped
  EXPECT_EQ(p.min, 1.0);
  EXPECT_EQ(p.max, 3.0);
  EXPECT_EQ(p.p50, 2.0);
  EXPECT_DOUBLE_EQ(p.mean, 2.0);
  EXPECT_EQ(describe({}).count, 0u);
}

TEST(SweepResults, MetricsFlattenToSortedDottedNumericColumns) {
  nlohmann::json m = {{"controller", "posture_ct"},
                      {"max_abs_torque", {{"l_knee", 1.5}, {"l_hip", 2}}},
                      {"ok", true},
                      {"per_step", nlohmann::json::array({1, 2})},
                      {"wall_time_s", 0.3},
                      {"nested", {{"real_time_factor", 40.0}, {"x", -1}}}};
  std::map<std::string, std::string> cells{{"ok", "keep"}};
  flattenMetrics(m, "", cells);
  EXPECT_EQ(cells.at("max_abs_torque.l_knee"), "1.5");
  EXPECT_EQ(cells.at("max_abs_torque.l_hip"), "2");
  EXPECT_EQ(cells.at("nested.x"), "-1");
  EXPECT_EQ(cells.at("ok"), "keep");  // existing (fixed) cells win
  EXPECT_EQ(cells.count("controller"), 0u);  // strings skipped
  EXPECT_EQ(cells.count("per_step"), 0u);    // arrays skipped
  EXPECT_EQ(cells.count("wall_time_s"), 0u);  // wall clock is not reproducible
  EXPECT_EQ(cells.count("nested.real_time_factor"), 0u);
  EXPECT_EQ(formatDouble(0.1), "0.10000000000000001");  // %.17g round-trips
}

ResultRow row(int64_t index, std::map<std::string, std::string> cells) {
  ResultRow r;
  r.index = index;
  cells["index"] = std::to_string(index);
  r.cells = std::move(cells);
  return r;
}

TEST(SweepResults, CsvRoundTripsQuotedCellsAndMissingMetrics) {
  ResultTable t;
  t.fixed = fixedColumns({"plant.friction"});
  EXPECT_EQ(t.fixed, (std::vector<std::string>{"index", "seed", "plant.friction", "status", "fall_category",
                                               "fall_detail", "error", "duration_s", "steps"}));
  t.rows.push_back(row(1, {{"seed", "9"}, {"plant.friction", "0.5"}, {"status", "fell"}, {"fall_category", "hip_low"},
                           {"fall_detail", "t = 0.1 s: hip \"low\", below 0.3"},
                           {"error", "line1\nline2"}, {"duration_s", "0.1"}, {"steps", "0"}}));
  t.rows.push_back(row(0, {{"seed", "8"}, {"plant.friction", "1"}, {"status", "completed"},
                           {"fall_category", ""}, {"fall_detail", ""}, {"error", ""}, {"duration_s", "0.2"},
                           {"steps", "0"}, {"z.metric", "3.5"}, {"a.metric", "1"}}));
  const std::string csv = toCsv(t);
  EXPECT_EQ(csv,
            "index,seed,plant.friction,status,fall_category,fall_detail,error,duration_s,steps,a.metric,z.metric\n"
            "0,8,1,completed,,,,0.2,0,1,3.5\n"
            "1,9,0.5,fell,hip_low,\"t = 0.1 s: hip \"\"low\"\", below 0.3\",\"line1\nline2\",0.1,0,,\n");
  const fs::path path = fivelink::testing::tempPath("results_test.csv");
  writeFileAtomic(path.string(), csv);
  const ResultTable back = readCsv(path.string(), t.fixed);
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[1].cells.at("error"), "line1\nline2");
  EXPECT_EQ(back.rows[1].cells.count("a.metric"), 0u);
  EXPECT_EQ(toCsv(back), csv);  // byte-identical after a round trip

  EXPECT_THROW(readCsv(path.string(), fixedColumns({"plant.other"})), std::runtime_error);
  writeFileAtomic(path.string(), csv + "2,3\n");
  EXPECT_THROW(readCsv(path.string(), t.fixed), std::runtime_error);  // short record
  EXPECT_THROW(parseCsv("a,\"b\n", "x.csv"), std::runtime_error);     // unterminated
}

TEST(SweepResults, SummaryCountsEachStatusAndPercentilesOfCompletedRuns) {
  SweepManifest m;
  m.name = "s";
  m.total = 6;
  m.params = {"p"};
  ResultTable t;
  t.fixed = fixedColumns(m.params);
  // Runs 0-2 complete (0 and 1 settle), 3 falls, 4 diverges, 5 is an error.
  const char* status[6] = {"completed", "completed", "completed", "fell", "diverged", "error"};
  for (int i = 0; i < 6; ++i) {
    t.rows.push_back(row(i, {{"seed", "1"}, {"p", std::to_string(i)}, {"status", status[i]},
                             {"fall_category", i == 3 ? "hip_low" : ""}, {"fall_detail", i == 3 ? "t = 1 s: hip low" : ""},
                             {"error", i >= 4 ? "boom" : ""}, {"duration_s", i >= 3 ? "0.5" : "1"}, {"steps", "0"},
                             {"zeta0_settled", i < 2 ? "1" : "0"}, {"m", std::to_string(10 * i)}}));
  }
  const nlohmann::json s = sweepSummary(m, t);
  EXPECT_EQ(s["runs"], 6);
  EXPECT_EQ(s["status_counts"]["completed"], 3);
  EXPECT_EQ(s["status_counts"]["fell"], 1);
  EXPECT_EQ(s["status_counts"]["diverged"], 1);
  EXPECT_EQ(s["status_counts"]["error"], 1);
  EXPECT_EQ(s["completed_settled"], 2);  // completed and recovered, counted apart
  EXPECT_DOUBLE_EQ(s["survival_rate"].get<double>(), 0.5);
  // Histograms group by category, not by the free text with its time.
  EXPECT_EQ(s["fall_categories"]["hip_low"], 1);
  EXPECT_EQ(s["fall_categories"].size(), 1u);
  // Statistics over the 3 completed runs (m = 0, 10, 20).
  EXPECT_EQ(s["metrics"]["m"]["count"], 3);
  EXPECT_DOUBLE_EQ(s["metrics"]["m"]["p50"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(s["metrics"]["m"]["p95"].get<double>(), 19.0);  // 10 + 0.9·10
  EXPECT_DOUBLE_EQ(s["metrics"]["duration_s"]["min"].get<double>(), 1.0);
  EXPECT_FALSE(s["metrics"].contains("p"));  // parameters are not metrics
  EXPECT_FALSE(s["metrics"].contains("seed"));
}

TEST(SweepResults, ManifestRoundTripsAndRejectsGarbage) {
  SweepManifest m;
  m.name = "s";
  m.sweep_file = "a/b.toml";
  m.hash = 0xdeadbeefcafef00dULL;
  m.seed = 42;
  m.total = 10;
  m.shard = ShardSpec{2, 3};
  m.runs = 3;
  m.params = {"x", "y"};
  const SweepManifest b = SweepManifest::fromJson(m.toJson(), "m.json");
  EXPECT_EQ(b.hash, m.hash);
  EXPECT_EQ(b.shard.k, 2);
  EXPECT_EQ(b.shard.n, 3);
  EXPECT_EQ(b.params, m.params);
  nlohmann::json bad = m.toJson();
  bad.erase("total");
  EXPECT_THROW(SweepManifest::fromJson(bad, "m.json"), std::runtime_error);
}

}  // namespace
}  // namespace fivelink::harness
