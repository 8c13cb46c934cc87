// `fivelink bench` plumbing: timings are produced and reported (never
// asserted against a speed: a slow or loaded machine must not fail a test).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/bench.h"

namespace fivelink::harness {
namespace {

TEST(Bench, ReportsStepTimingsAndThroughput) {
  BenchOptions o;
  o.scenarios = {std::string(FIVELINK_TEST_SOURCE_DIR) + "/bench/scenarios/dehghani_stand.toml"};
  o.batches = 3;
  o.steps_per_batch = 20;
  o.sweep_runs = 2;
  o.sweep_duration = 0.02;
  o.jobs = {1, 2};
  o.scale_runs = {2, 5};
  const BenchReport r = runBench(o);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].plant, "dehghani_rigid");
  EXPECT_EQ(r.steps[0].controller, "posture_ct");
  EXPECT_EQ(r.steps[0].batches, 3);
  EXPECT_GT(r.steps[0].mj_step_ns, 0.0);
  EXPECT_GT(r.steps[0].harness_step_ns, 0.0);
  EXPECT_DOUBLE_EQ(r.steps[0].ratio, r.steps[0].harness_step_ns / r.steps[0].mj_step_ns);
  ASSERT_EQ(r.sweeps.size(), 2u);
  EXPECT_EQ(r.sweeps[0].jobs, 1);
  EXPECT_EQ(r.sweeps[1].jobs, 2);
  EXPECT_EQ(r.sweeps[1].runs, 2);
  EXPECT_GT(r.sweeps[1].runs_per_s, 0.0);
  const nlohmann::json j = r.toJson();
  EXPECT_TRUE(j["plants"][0].contains("ratio"));
  EXPECT_TRUE(j["sweep_throughput"][1].contains("runs_per_s"));
  EXPECT_GT(r.steps[0].setup_ms, 0.0);  // measured, never compared with a speed
  EXPECT_DOUBLE_EQ(j["setup_ms"].get<double>(), r.steps[0].setup_ms);
  ASSERT_TRUE(j.contains("sweep_scaling"));
  EXPECT_EQ(j["sweep_scaling"]["jobs"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(j["sweep_scaling"]["speedup"].get<double>(),
                   r.sweeps[1].runs_per_s / r.sweeps[0].runs_per_s);
  EXPECT_THAT(r.text(), ::testing::HasSubstr("dehghani_rigid"));
  // The sweep-scale row: both counts run, numbers reported, none judged.
  ASSERT_TRUE(r.sweep_scale.has_value());
  const SweepScaleTiming& sc = *r.sweep_scale;
  ASSERT_EQ(sc.points.size(), 2u);
  EXPECT_EQ(sc.points[0].runs, 2);
  EXPECT_EQ(sc.points[1].runs, 5);
  EXPECT_EQ(sc.jobs, 2);
  EXPECT_GT(sc.points[1].peak_rss_mb, 0.0);
  EXPECT_GT(sc.points[1].run_cpu_s, 0.0);
  EXPECT_GT(sc.metric_columns, 10);  // duration_s, steps and the run's metrics
  EXPECT_DOUBLE_EQ(sc.percentile_bytes_per_run, 8.0 * sc.metric_columns);
  EXPECT_DOUBLE_EQ(sc.rss_ratio, sc.points[1].peak_rss_mb / sc.points[0].peak_rss_mb);
  EXPECT_EQ(sc.overhead_mj_steps, 0.0);  // no step row of baseline_muwu_stand in this bench
  EXPECT_TRUE(j.contains("sweep_scale"));
  EXPECT_EQ(j["sweep_scale"]["points"][1]["runs"], 5);
  EXPECT_THAT(r.text(), ::testing::HasSubstr("sweep scale, 2 jobs"));
}

TEST(Bench, SweepScaleOverheadIsCountedInBareStepsOfTheSameRun) {
  BenchOptions o;
  o.scenarios = {std::string(FIVELINK_TEST_SOURCE_DIR) + "/scenarios/baseline_muwu_stand.toml"};
  o.batches = 3;
  o.steps_per_batch = 20;
  o.jobs = {};
  o.scale_runs = {1, 3};
  const BenchReport r = runBench(o);
  ASSERT_TRUE(r.sweep_scale.has_value());
  EXPECT_DOUBLE_EQ(r.sweep_scale->overhead_mj_steps,
                   1e3 * r.sweep_scale->overhead_us_per_run / r.steps[0].mj_step_ns);
  EXPECT_THROW(benchSweepScale(o.scenarios[0], {3, 3}, 0.02, 1), std::invalid_argument);
  EXPECT_THROW(benchSweepScale(o.scenarios[0], {5}, 0.02, 1), std::invalid_argument);
}

TEST(Bench, RejectsBadSizesAndScenariosThatEndAtOnce) {
  const Scenario s =
      loadScenario(std::string(FIVELINK_TEST_SOURCE_DIR) + "/scenarios/baseline_dehghani_collapse.toml");
  EXPECT_THROW(benchSteps(s, 2, 100), std::invalid_argument);
  EXPECT_THROW(benchSteps(s, 3, 5), std::invalid_argument);
  // The passive collapse falls long before 20000 steps (5 s): no steady batch.
  EXPECT_THROW(benchSteps(s, 3, 20000), std::runtime_error);
}

}  // namespace
}  // namespace fivelink::harness
