// Quintic time-scale trajectories (seed 002 eq. 34) and the Table 2 IK.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "gait/inverse_kinematics.h"
#include "gait/timescale/trajectory.h"
#include "gait/gait_fixture.h"
#include "model/five_link_model.h"
#include "model/params.h"

namespace fivelink::gait {
namespace {

TEST(Trajectory, FromKnotsReproducesKnotsAndDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rnd = [&] { Vec5 v; for (int i = 0; i < 5; ++i) v(i) = u(rng); return v; };
  const Vec5 q0 = rnd(), qm = rnd(), q1 = rnd(), d0 = rnd(), dm = rnd(), d1 = rnd();
  const auto t = TimeScaleTrajectory::fromKnots(q0, qm, q1, d0, dm, d1);
  // Knot conditions are solved by a 6x6 inverse: round-off ~1e-14 observed.
  EXPECT_LT((t.q(0.0) - q0).norm(), 1e-12);
  EXPECT_LT((t.q(0.5) - qm).norm(), 1e-12);
  EXPECT_LT((t.q(1.0) - q1).norm(), 1e-12);
  EXPECT_LT((t.dq(0.0) - d0).norm(), 1e-12);
  EXPECT_LT((t.dq(0.5) - dm).norm(), 1e-12);
  EXPECT_LT((t.dq(1.0) - d1).norm(), 1e-12);
  // Central differences with h = 1e-5: truncation plus round-off ~1.4e-8 observed.
  const double h = 1e-5, s = 0.37;
  const TrajectoryPoint p = t.eval(s);
  EXPECT_LT((p.dq - (t.q(s + h) - t.q(s - h)) / (2 * h)).norm(), 1e-7);
  EXPECT_LT((p.ddq - (t.dq(s + h) - t.dq(s - h)) / (2 * h)).norm(), 1e-7);
}

TEST(InverseKinematics, Table2PosturesPlaceHipAndHeel) {
  const model::FiveLinkModel m(model::namedParams("dehghani"));
  const auto& chain = m.chain(model::Leg::kLeft);
  const GaitTargets t = testing::table2().targets;
  for (const PostureTarget& target : {t.mid, t.end}) {
    const Vec5 th = solvePosture(chain, target);
    const auto k = chain.kinematics(th);
    // Closed-form IK: exact up to trigonometric round-off (~1e-15).
    EXPECT_LT((k.hip - target.hip).norm(), 1e-12);
    EXPECT_LT((k.foot_swing - target.swing_heel).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(th(2), 0.0);
    EXPECT_GT(th(0) - th(1), 0.0);  // stance knee bent forward
    EXPECT_GT(th(4) - th(3), 0.0);  // swing knee bent forward
  }
}

TEST(InverseKinematics, UnreachableTargetThrowsNamingTheDistance) {
  const model::FiveLinkModel m(model::namedParams("dehghani"));
  PostureTarget far;
  far.hip = Vec2(0.0, 1.2);  // leg is 0.9 m long
  far.swing_heel = Vec2(0.0, 0.3);
  try {
    solvePosture(m.chain(model::Leg::kLeft), far);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("out of reach"), std::string::npos) << e.what();
  }
  EXPECT_THROW(testing::table2().atStep(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace fivelink::gait
