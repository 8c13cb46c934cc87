// HZD walking on the rigid MuJoCo plant: 25 steps settle near the restricted
// Poincaré map's fixed point, and from 0.8 of it the engine converges in the
// number of steps the map predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gait/gait_robot.h"
#include "gait/hzd/hzd_gait_file.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "gait/steps_to_converge.h"
#include "harness/harness_fixture.h"
#include "model/robot_file.h"

namespace fivelink::harness::test {
namespace {

class HzdWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(HzdWalk, TwentyFiveStepsSettleAtTheFixedPoint) {
  const Scenario s = loadWithOverrides(sourcePath(std::string("scenarios/") + GetParam() + ".toml"), "");
  const RunResult r = runQuiet(s);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_EQ(r.steps, 25);
  const double offset = r.metrics["zeta0_offset"].get<double>();
  std::printf("%s: zeta0_offset %.5f, zeta0_predicted %.4f\n", GetParam(), offset,
              r.metrics["zeta0_predicted"].get<double>());
  // The converged σ⁺ within 2 % of the map's σ⁺* (observed −0.27 % RABBIT,
  // −0.67 % dehghani: the engine's impact lasts a few ms and the stance foot
  // slides a little, where the map's impact is instantaneous and rigid).
  EXPECT_LT(std::abs(offset), 0.02);
}

TEST_P(HzdWalk, FromEightTenthsTheStepsToConvergeAreTheMapsCount) {
  const Scenario s = loadWithOverrides(sourcePath(std::string("scenarios/") + GetParam() + ".toml"),
                                       "initial.zeta_scale = 0.8\n");
  const RunResult r = runQuiet(s);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  ASSERT_TRUE(r.metrics["steps_to_converge"].is_number_integer()) << r.metrics["steps_to_converge"];
  const int engine = r.metrics["steps_to_converge"].get<int>();
  // The map's count from σ⁺ = 0.8σ⁺* with the same 2 % rule.
  const std::string gait_path = sourcePath(std::string("models/gaits/") + GetParam() + ".json");
  const gait::HzdGaitFile g = gait::loadHzdGaitFile(gait_path);
  const model::FiveLinkModel m(gait::loadGaitRobot(gait::robotShell(g), gait_path, "").params);
  const gait::HzdAnalysis a = gait::analyzeHzdGait(m, g.gait, g.stance, {200, g.mu});
  const gait::PredictedSteps p = gait::predictedSteps(a.map, 0.8, 0.02);
  std::printf("%s from 0.8: engine %d steps, map %d steps\n", GetParam(), engine, p.steps);
  ASSERT_GE(p.steps, 1);
  // Observed: RABBIT 6 and 6, dehghani 11 and 11.
  EXPECT_LE(std::abs(engine - p.steps), 2);
}

INSTANTIATE_TEST_SUITE_P(Robots, HzdWalk, ::testing::Values("rabbit_hzd", "dehghani_hzd"));

}  // namespace
}  // namespace fivelink::harness::test
