// A push changes the robot's linear momentum by its impulse: over a window
// around the push, M Δv_com − Σ dt (F_ground + M g) (the momentum the ground
// and gravity do not explain) equals Σ dt F_push = F·T. Checked on the torso
// on rigid ground and on the stance shank on Hunt-Crossley ground, whose
// own force on that body is added to the push, not written over it.
#include <gtest/gtest.h>

#include <cmath>

#include "disturbance_fixture.h"
#include "engine/plant.h"

namespace fivelink::harness::test {
namespace {

/// Returns the link the push acted on (from the summary).
int expectImpulse(const Scenario& s, const model::Vec2& impulse) {
  Session session(s, false, false);
  const Balance b = balance(session, 0.19, 0.25);
  // Σ dt F_push is the keys' F·T: 80 engine steps of 0.25 ms carry the force.
  EXPECT_NEAR(b.pushed.x(), impulse.x(), 1e-9);
  EXPECT_NEAR(b.pushed.y(), impulse.y(), 1e-9);
  // The balance closes to 1 % of |F T| (1.2 N s): the mass matrix changes with
  // the configuration within each semi-implicit Euler step, O(dt) per step.
  const double tol = 0.01 * impulse.norm();
  EXPECT_NEAR(b.unexplained.x(), impulse.x(), tol);
  EXPECT_NEAR(b.unexplained.y(), impulse.y(), tol);
  // Without the push the same balance closes to far less (the test can fail).
  Scenario none = s;
  none.disturbances.clear();
  Session quiet(none, false, false);
  const Balance q = balance(quiet, 0.19, 0.25);
  EXPECT_LT(q.unexplained.norm(), tol);
  const double link = appliedValue(session.summary(), 0, "body_link");
  return std::isnan(link) ? -1 : static_cast<int>(link);
}

TEST(PushTest, TorsoMomentumChangesByTheImpulseOnRigidGround) {
  const Scenario s = nominalWith(R"(
[[disturbance]]
kind = "push"
magnitude = 60.0
direction_deg = 30.0
duration = 0.02
start = 0.2
)");
  const double a = 30.0 * M_PI / 180.0;
  EXPECT_EQ(expectImpulse(s, 60.0 * 0.02 * model::Vec2(std::cos(a), std::sin(a))),
            static_cast<int>(engine::Link::kTorso));
}

TEST(PushTest, StanceShankPushActsOnHuntCrossleyGround) {
  const Scenario s = nominalWith(R"(
[[disturbance]]
kind = "push"
name = "kick"
magnitude = 60.0
direction_deg = 0.0
duration = 0.02
start = 0.2
body = "stance_shank"
)", "", "scenarios/dehghani_hunt_crossley.toml");
  // A shank: the left one while the run starts on the left leg.
  const int link = expectImpulse(s, model::Vec2(60.0 * 0.02, 0.0));
  EXPECT_TRUE(link == static_cast<int>(engine::Link::kLeftShank) || link == static_cast<int>(engine::Link::kRightShank));
}

TEST(PushTest, AfterTouchdownStartsAtThePhaseOfTheStep) {
  const Scenario s = nominalWith(R"(
[[disturbance]]
kind = "push"
magnitude = 20.0
duration = 0.05
after_touchdown = 2
phase = 0.5
)", "stop.max_steps = 3");
  Session session(s, true, false);
  while (session.step()) {
  }
  const RunSummary r = session.summary();
  ASSERT_EQ(r.disturbances.size(), 1u);
  const double started = appliedValue(r, 0, "started_at_s");
  ASSERT_GE(session.gaitClock().count(), 2);
  // Touchdowns 1 and 2 of the harness's own clock, at 0.5 of the step they bound
  // (one engine step of 0.25 ms: the push starts on a step boundary).
  const auto& steps = r.walk->steps;
  ASSERT_GE(steps.size(), 2u);
  const double t1 = steps[0].t_touchdown, t2 = steps[1].t_touchdown;
  EXPECT_NEAR(started, t2 + 0.5 * (t2 - t1), 0.001);
  // The trace carries the push force.
  bool seen = false;
  for (const auto& c : session.trace()->columns()) seen = seen || c.name == "push_push_fx";
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace fivelink::harness::test
