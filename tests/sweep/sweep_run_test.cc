// The sweep runner and merge: thread-count and shard independence, error
// rows, sweep-file errors, merge checks, and a small real MuJoCo sweep run
// with --jobs 2 and as 2 shards + merge, byte-identical.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_io.h"

#include "sweep/temp_path.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "harness/sweep/merge.h"
#include "harness/sweep/sweep.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSource = FIVELINK_TEST_SOURCE_DIR;

fs::path tempDir(const std::string& name) {
  const fs::path d = fivelink::testing::tempPath("run_test") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using fivelink::testing::slurp;

SweepSpec sweepOf(const std::string& body, const std::string& name) {
  const fs::path path = tempDir("specs_" + name) / (name + ".toml");
  std::ofstream(path) << "base = \"" << kSource << "/scenarios/baseline_muwu_stand.toml\"\n"
                      << "name = \"" << name << "\"\nseed = 99\n" << body;
  return loadSweep(path.string());
}

const char* kFakeBody = R"(
[[axis]]
key = "plant.friction"
grid = { from = 0.2, to = 1.0, count = 5 }
[montecarlo]
count = 3
[[montecarlo.param]]
key = "controller.mismatch.torso_mass"
dist = "uniform"
low = 0.5
high = 1.5
)";

/// A fake run: metrics are a function of the scenario only; it sleeps a
/// little so threads interleave, "falls" at low friction and throws at 0.2.
RunResult fakeRun(const Scenario& s, const RunOptions& o) {
  EXPECT_TRUE(o.out_dir.empty());
  EXPECT_TRUE(o.quiet);
  const double mu = s.plant.friction.value();
  if (mu < 0.25) throw std::runtime_error("fake divergence at mu = " + std::to_string(mu));
  std::this_thread::sleep_for(std::chrono::microseconds(200));
  RunResult r;
  if (mu < 0.5) {
    r.status = RunStatus::kFell;
    r.fall_category = FallCategory::kHipLow;
    r.fall_detail = "slipped, \"fake\"";
  }
  r.duration_s = mu;
  r.metrics = {{"score", mu * s.controller.mismatch.torso.mass},
               {"nested", {{"a", 1}, {"b", true}}},
               {"controller", "fake"}};
  if (mu > 0.9) r.metrics["only_high"] = 1.0;  // a metric some rows lack
  r.wall.stepping = 1e-3 * mu;  // must not leak into results.csv
  return r;
}

TEST(Sweep, ResultsDoNotDependOnJobsOrShards) {
  const SweepSpec spec = sweepOf(kFakeBody, "fake");
  ASSERT_EQ(spec.runCount(), 15);
  SweepOptions o;
  o.run = fakeRun;
  o.progress = false;
  o.jobs = 1;
  const fs::path j1 = tempDir("fake_j1"), j2 = tempDir("fake_j2");
  o.out_dir = j1.string();
  const SweepOutcome one = runSweep(spec, o);
  o.jobs = 2;
  o.out_dir = j2.string();
  const SweepOutcome two = runSweep(spec, o);
  EXPECT_EQ(two.jobs, 2);
  const std::string csv1 = slurp(j1 / "results.csv");
  const std::string csv2 = slurp(j2 / "results.csv");
  ASSERT_FALSE(csv1.empty());
  EXPECT_EQ(csv1, csv2);

  // Rows: 3 errors (mu = 0.2), 3 falls (mu = 0.4), wall time absent.
  EXPECT_EQ(one.summary["runs"], 15);
  EXPECT_EQ(one.summary["status_counts"]["error"], 3);
  EXPECT_EQ(one.summary["status_counts"]["fell"], 3);
  EXPECT_EQ(one.summary["status_counts"]["completed"], 9);
  EXPECT_THAT(csv1, HasSubstr("fake divergence at mu = 0.2"));
  EXPECT_THAT(csv1.substr(0, csv1.find('\n')),
              ::testing::StrEq("index,seed,plant.friction,controller.mismatch.torso_mass,status,"
                               "fall_category,fall_detail,error,duration_s,steps,nested.a,nested.b,only_high,"
                               "score"));
  EXPECT_THAT(csv1, ::testing::Not(HasSubstr("wall")));

  // Three shards, merged, reproduce the file byte for byte, summary too.
  std::vector<std::string> dirs;
  o.jobs = 2;
  for (int k = 1; k <= 3; ++k) {
    o.shard = ShardSpec{k, 3};
    o.out_dir = tempDir("fake_shard" + std::to_string(k)).string();
    const SweepOutcome part = runSweep(spec, o);
    EXPECT_EQ(part.table.rows.size(), 5u);
    EXPECT_EQ(part.manifest.runs, 5);
    dirs.push_back(o.out_dir);
  }
  const fs::path merged = tempDir("fake_merged");
  mergeShardsTo({dirs[2], dirs[0], dirs[1]}, merged.string());  // any order
  EXPECT_EQ(slurp(merged / "results.csv"), csv1);
  EXPECT_EQ(slurp(merged / "summary.json"), slurp(j1 / "summary.json"));

  // Merge refuses incomplete, duplicated or foreign shard sets.
  EXPECT_THAT([&] { try { mergeShards({dirs[0], dirs[1]}); } catch (const std::exception& e) { return std::string(e.what()); } return std::string(); }(),
              HasSubstr("index 2 is missing (shard 3/3"));
  EXPECT_THAT([&] { try { mergeShards({dirs[0], dirs[1], dirs[1]}); } catch (const std::exception& e) { return std::string(e.what()); } return std::string(); }(),
              HasSubstr("shard 2/3 is given twice"));
  const SweepSpec other = sweepOf(std::string(kFakeBody) + "[set]\nstop.duration = 0.4\n", "fake");
  o.shard = ShardSpec{3, 3};
  o.out_dir = tempDir("other_shard3").string();
  runSweep(other, o);
  EXPECT_THAT([&] { try { mergeShards({dirs[0], dirs[1], o.out_dir}); } catch (const std::exception& e) { return std::string(e.what()); } return std::string(); }(),
              HasSubstr("is not a shard of the same sweep"));
  // A shard folder whose results lost a row.
  const fs::path cut = tempDir("fake_cut");
  fs::copy(dirs[2], cut, fs::copy_options::overwrite_existing);
  std::string text = slurp(cut / "results.csv");
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(cut / "results.csv", std::ios::trunc) << text;
  EXPECT_THROW(mergeShards({dirs[0], dirs[1], cut.string()}), std::runtime_error);
}

TEST(Sweep, ScenarioErrorsInARunAreSweepErrors) {
  const SweepSpec spec = sweepOf(kFakeBody, "bad_run");
  SweepOptions o;
  o.progress = false;
  o.jobs = 2;
  o.run = [](const Scenario& s, const RunOptions&) -> RunResult {
    if (s.plant.friction.value() > 0.9) throw ScenarioError("controller.options.kp = -1 is outside");
    return RunResult{};
  };
  try {
    runSweep(spec, o);
    ADD_FAILURE() << "no error";
  } catch (const SweepError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("bad_run.toml: run 12"));  // lowest failing index
    EXPECT_THAT(std::string(e.what()), HasSubstr("controller.options.kp"));
  }
  // A bad swept value is rejected before any run starts.
  const SweepSpec bad = sweepOf("[[axis]]\nkey = \"stop.duration\"\nvalues = [0.1, -2.0]\n", "bad_value");
  int calls = 0;
  o.run = [&](const Scenario&, const RunOptions&) { ++calls; return RunResult{}; };
  EXPECT_THROW(runSweep(bad, o), SweepError);
  EXPECT_EQ(calls, 0);
}

// A small real sweep on the MuJoCo plant: 6 runs of 0.2 s of the baseline.
TEST(Sweep, RealSweepWithTwoJobsEqualsTwoShardsMerged) {
  const std::string sweep_file = kSource + "/scenarios/sweeps/baseline_small.toml";
  const SweepSpec spec = loadSweep(sweep_file);
  ASSERT_EQ(spec.runCount(), 6);
  SweepOptions o;
  o.progress = false;
  o.jobs = 2;
  const fs::path whole = tempDir("real_whole");
  o.out_dir = whole.string();
  const SweepOutcome all = runSweep(spec, o);
  std::vector<std::string> dirs;
  for (int k = 1; k <= 2; ++k) {
    o.shard = ShardSpec{k, 2};
    o.jobs = 1;
    o.out_dir = tempDir("real_shard" + std::to_string(k)).string();
    runSweep(spec, o);
    dirs.push_back(o.out_dir);
  }
  const fs::path merged = tempDir("real_merged");
  mergeShardsTo(dirs, merged.string());
  const std::string csv = slurp(whole / "results.csv");
  EXPECT_EQ(slurp(merged / "results.csv"), csv);
  EXPECT_EQ(slurp(merged / "summary.json"), slurp(whole / "summary.json"));
  // Real content: 6 rows with the harness metrics of real MuJoCo runs. (The
  // outcome, fell or not, is the suite's business, not this test's.)
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_THAT(csv, HasSubstr("max_abs_torque."));
  EXPECT_THAT(csv, HasSubstr("min_hip_height"));
  for (const auto& row : all.table.rows) {
    const double t = std::stod(row.cells.at("duration_s"));
    EXPECT_GT(t, 0.0) << row.index;
    EXPECT_LT(t, 0.2 + 1e-3) << row.index;  // [set] stop.duration = 0.2 s, one dt of slack
  }
  EXPECT_EQ(all.summary["metrics"]["duration_s"]["count"], 6);
}

}  // namespace
}  // namespace fivelink::harness
