// `fivelink bench` plumbing: timings are produced and reported (never
// asserted against a speed: a slow or loaded machine must not fail a test).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/bench.h"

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
