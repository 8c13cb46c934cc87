// The PD walking example (controllers/walking/pd_walker.cc, scenario
// scenarios/dehghani_pd_walk.toml) on the rigid engine: it walks a few steps,
// and its signals reach the summary metrics (tracking-error statistics, ζ0
// per step) through the harness.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

TEST(PdWalk, WalksAFewStepsAndItsSignalsReachTheMetrics) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/dehghani_pd_walk.toml"), "stop.max_steps = 4\n");
  const RunResult r = runQuiet(s);
  const nlohmann::json& m = r.metrics;
  std::printf("pd_walk: %s steps=%d t=%.3f s %s\n", toString(r.status), r.steps, r.duration_s,
              r.fall_detail.c_str());
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_EQ(r.steps, 4);
  // Tracking statistics of a walking controller come per step from the
  // tracking_error signals.
  ASSERT_TRUE(m.contains("rms_tracking_error_per_step"));
  EXPECT_EQ(m["rms_tracking_error_per_step"].size(), 4u);
  for (const auto& e : m["rms_tracking_error_per_step"]) {
    EXPECT_GT(e.get<double>(), 0.0);
    EXPECT_LT(e.get<double>(), 0.3);
  }
  // The phase signal reaches s at each touchdown.
  ASSERT_TRUE(m.contains("s_at_touchdown"));
  EXPECT_EQ(m["s_at_touchdown"].size(), 4u);
  // ζ0 per step (the start plus one per touchdown) and per-step records.
  ASSERT_TRUE(m.contains("zeta0"));
  EXPECT_EQ(m["zeta0"].size(), 5u);
  ASSERT_TRUE(m.contains("zeta0_predicted"));
  ASSERT_TRUE(m.contains("per_step"));
  EXPECT_EQ(m["per_step"].size(), 4u);
  EXPECT_TRUE(m["per_step"][0].contains("rms_tracking_error_rad"));
}

}  // namespace
}  // namespace fivelink::harness::test
