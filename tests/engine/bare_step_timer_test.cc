// engine::timeBareSteps: advances the plant by exactly `steps` MuJoCo steps
// (time += steps * dt, ctrl untouched) and reports a positive time per step.
#include <gtest/gtest.h>

#include "engine/bare_step_timer.h"
#include "engine_fixture.h"

namespace fivelink::testing {
namespace {

TEST_F(EngineTest, BareStepTimerAdvancesExactlyTheStepsItTimes) {
  engine::Plant plant = engine::Plant::fromNamed("dehghani", "rigid");
  const int knee = plant.actuatorId("l_knee");
  ASSERT_GE(knee, 0);
  plant.setCtrl(knee, 0.5);
  const double t0 = plant.time();
  const double ns = engine::timeBareSteps(plant, 20);
  EXPECT_GT(ns, 0.0);
  EXPECT_NEAR(plant.time(), t0 + 20 * plant.timestep(), 1e-12);
  EXPECT_EQ(plant.data()->ctrl[knee], 0.5);
  expectNoWarnings(plant);
}

}  // namespace
}  // namespace fivelink::testing
