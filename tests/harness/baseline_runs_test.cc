// The two baseline scenarios on MuJoCo: the passive dehghani collapse must
// be caught by the fall detector, and the joint-space CT/PD posture
// controller must hold the muwu2004 double-support stance.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

using ::testing::HasSubstr;

TEST(BaselineRuns, PassiveCollapseIsDetectedAsAFall) {
  const Scenario s = loadScenario(sourcePath("scenarios/baseline_dehghani_collapse.toml"));
  const RunResult r = runQuiet(s);
  std::printf("collapse: %s (%s) at %.3f s: %s\n", toString(r.status), toString(r.fall_category), r.duration_s,
              r.fall_detail.c_str());
  EXPECT_EQ(r.status, RunStatus::kFell);
  EXPECT_EQ(r.fall_category, FallCategory::kHipLow);
  EXPECT_TRUE(r.error.empty()) << r.error;  // a fall, not a divergence
  EXPECT_FALSE(r.fall_detail.empty());
  // The hip drops first (observed: hip 0.450 m above the lower foot at
  // t = 0.438 s); the reason names the stop condition that fired.
  EXPECT_THAT(r.fall_detail, HasSubstr("stop.min_hip_height"));
  // Caught within its 3 s duration, at the time a passive collapse from
  // near-upright takes (observed 0.438 s; 0.2-1.0 s brackets it while still
  // failing for a detector that fires at t = 0 or only at the end).
  EXPECT_GT(r.duration_s, 0.2);
  EXPECT_LT(r.duration_s, 1.0);
  EXPECT_EQ(r.steps, 0);
}

TEST(BaselineRuns, MuwuStandHoldsTheStance) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/baseline_muwu_stand.toml"),
                                       "stop.duration = 0.3");
  const RunResult r = runQuiet(s);
  const auto& m = r.metrics;
  std::printf("muwu stand 0.3 s: %s err x_h=%.3g y_h=%.3g theta3=%.3g, Fn min L=%.4g R=%.4g, "
              "slip L=%.3g R=%.3g mm, lift L=%.3g R=%.3g mm\n",
              toString(r.status), m["max_abs_error"]["x_h"].get<double>(), m["max_abs_error"]["y_h"].get<double>(),
              m["max_abs_error"]["theta3"].get<double>(), m["min_normal_force"]["left"].get<double>(),
              m["min_normal_force"]["right"].get<double>(), m["foot_slip_mm"]["left"].get<double>(),
              m["foot_slip_mm"]["right"].get<double>(), m["foot_lift_mm"]["left"].get<double>(),
              m["foot_lift_mm"]["right"].get<double>());
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_NEAR(r.duration_s, 0.3, 1e-3);  // ran to the end (one engine step of slack)
  // A held posture from a consistent start. Observed max errors 0.022 mm
  // (x_h), 0.013 mm (y_h), 4.7e-5 rad (theta3): the contact settling at
  // t = 0. Bounds ~10x: 0.25 mm and 5e-4 rad (the posture-holding target is < 1 mm, 0.01 rad).
  EXPECT_LT(m["max_abs_error"]["x_h"].get<double>(), 2.5e-4);
  EXPECT_LT(m["max_abs_error"]["y_h"].get<double>(), 2.5e-4);
  EXPECT_LT(m["max_abs_error"]["theta3"].get<double>(), 5e-4);
  // Load sharing keeps both feet loaded throughout (observed min 165 N
  // left, 127 N right; > 0 is the double-support condition).
  EXPECT_GT(m["min_normal_force"]["left"].get<double>(), 0.0);
  EXPECT_GT(m["min_normal_force"]["right"].get<double>(), 0.0);
}

}  // namespace
}  // namespace fivelink::harness::test
