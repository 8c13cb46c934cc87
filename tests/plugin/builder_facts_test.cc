// What the built-in builders hand the harness for its evaluation
// (ControllerBuild::evaluation) and where the gait start's k
// (initial.zeta_scale, BuildInputs::gait_start) lands, seen through a
// Session as the runner sees it: law (40) gives its gait's fixed point and,
// when analytic_steps > 0, the analytic replay's start; pd_walk and hzd give
// the fixed point only; passive gives nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/walking/gait_fixed_point.h"
#include "controllers/walking/gait_prediction.h"
#include "controllers/walking/time_scale_replay.h"
#include "gait/gait_start.h"
#include "harness/harness_fixture.h"
#include "harness/run/controller_factory.h"
#include "harness/run/session.h"

namespace fivelink::harness::test {
namespace {

using controllers::GaitFixedPoint;
using controllers::TimeScaleReplay;

/// ζ0* the gait file records from its Poincaré analysis (fivelink gait analyze).
double recordedFixedPoint(const Scenario& s) {
  const auto gait = scenarioGait(s);
  EXPECT_NE(gait, nullptr);
  return gait->record.at("predicted").at("zeta0_star").get<double>();
}

TEST(BuilderFacts, Law40GivesTheFixedPointAndTheReplayStartAtTheScaledGaitStart) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/dehghani_nominal.toml"),
                                       "controller.options.analytic_steps = 5\ninitial.zeta_scale = 0.8\n");
  const Session session(s, false, false);
  const controllers::EvaluationFacts& facts = session.evaluationFacts();
  EXPECT_EQ(facts.size(), 3u);  // the fixed point, the replay and the gait's prediction (the audit's)
  const controllers::GaitPrediction* p = facts.find<controllers::GaitPrediction>();
  ASSERT_NE(p, nullptr);
  ASSERT_TRUE(p->rate && p->min_normal_force && p->step_time);
  EXPECT_GT(*p->rate, 0.0);  // Δζ² of a stable gait
  EXPECT_LT(*p->rate, 1.0);
  EXPECT_TRUE(p->failures.empty());
  const GaitFixedPoint* fp = facts.find<GaitFixedPoint>();
  ASSERT_NE(fp, nullptr);
  EXPECT_EQ(fp->zeta0, recordedFixedPoint(s));  // copied from the file, not computed again
  const TimeScaleReplay* r = facts.find<TimeScaleReplay>();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->steps, 5);
  EXPECT_EQ(r->stance0, model::Leg::kLeft);
  ASSERT_NE(r->tracker, nullptr);
  // The replay starts where the engine run starts: the gait at s = 0 with
  // θ̇ and ṡ scaled by k = 0.8 (one formula, gait/gait_start.h: equal bits).
  const auto gait = scenarioGait(s);
  const model::ChainState x0 = gait::gaitStartState(*gait, 0.8);
  EXPECT_EQ(r->x0.theta, x0.theta);
  EXPECT_EQ(r->x0.dtheta, x0.dtheta);
  EXPECT_EQ(r->phase0.s, 0.0);
  EXPECT_EQ(r->phase0.sdot, 0.8 * gait->sdot0);
}

TEST(BuilderFacts, Law40WithoutAnalyticStepsGivesNoReplay) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/dehghani_nominal.toml"),
                                       "controller.options.analytic_steps = 0\n");
  const Session session(s, false, false);
  EXPECT_EQ(session.evaluationFacts().find<TimeScaleReplay>(), nullptr);
  ASSERT_NE(session.evaluationFacts().find<GaitFixedPoint>(), nullptr);
  ASSERT_NE(session.evaluationFacts().find<controllers::GaitPrediction>(), nullptr);
  EXPECT_EQ(session.evaluationFacts().size(), 2u);
}

TEST(BuilderFacts, PdWalkGivesTheGaitFileFixedPointOnly) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/dehghani_pd_walk.toml"), "");
  const Session session(s, false, false);
  const GaitFixedPoint* fp = session.evaluationFacts().find<GaitFixedPoint>();
  ASSERT_NE(fp, nullptr);
  EXPECT_EQ(fp->zeta0, recordedFixedPoint(s));
  EXPECT_EQ(session.evaluationFacts().find<TimeScaleReplay>(), nullptr);
}

TEST(BuilderFacts, HzdGivesItsFixedPointAndScalesItsStartByK) {
  const Scenario s1 = loadWithOverrides(sourcePath("scenarios/dehghani_hzd.toml"), "initial.zeta_scale = 1.0\n");
  const Scenario s8 = loadWithOverrides(sourcePath("scenarios/dehghani_hzd.toml"), "initial.zeta_scale = 0.8\n");
  const Session a(s1, false, false);
  const Session b(s8, false, false);
  const GaitFixedPoint* fp = a.evaluationFacts().find<GaitFixedPoint>();
  ASSERT_NE(fp, nullptr);
  EXPECT_GT(fp->zeta0, 0.0);
  EXPECT_EQ(a.evaluationFacts().find<TimeScaleReplay>(), nullptr);
  // σ⁺* is a property of the gait on the plant's model, not of the start.
  ASSERT_NE(b.evaluationFacts().find<GaitFixedPoint>(), nullptr);
  EXPECT_EQ(b.evaluationFacts().find<GaitFixedPoint>()->zeta0, fp->zeta0);
  // The start is θ⁺ with θ̇ ∝ σ = k·σ⁺*: same angles, velocities times 0.8
  // (read back from the plant: its state maps are linear, so only rounding,
  // ~1e-15, separates them; 1e-9 would still catch a k applied twice or not at all).
  const auto& xa = a.observation().state;
  const auto& xb = b.observation().state;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(xb.theta(i), xa.theta(i), 1e-9);
    EXPECT_NEAR(xb.dtheta(i), 0.8 * xa.dtheta(i), 1e-9 * (1.0 + std::abs(xa.dtheta(i))));
  }
}

TEST(BuilderFacts, PassiveGivesNone) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/baseline_dehghani_collapse.toml"), "");
  const Session session(s, false, false);
  EXPECT_TRUE(session.evaluationFacts().empty());
}

}  // namespace
}  // namespace fivelink::harness::test
