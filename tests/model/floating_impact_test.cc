// The floating 7-DOF model (seed 002 §7) and the rigid impact map (§2.2).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "model/impact.h"
#include "model/test_states.h"

namespace fivelink::model {
namespace {

constexpr double kFdStep = 1e-5;

class Floating : public ::testing::TestWithParam<const char*> {
 protected:
  FiveLinkModel robot{namedParams(GetParam())};
  std::mt19937 rng{4242};
};

// World COM of link i as a function of the 7 coordinates.
Vec2 linkCom(const ChainModel& chain, const Vec7& q, int i) {
  return q.head<2>() + chain.kinematics(q.tail<5>()).com[i];
}

TEST_P(Floating, MassMatrixAndBiasFromLagrangian) {
  for (Leg stance : {Leg::kLeft, Leg::kRight}) {
    const FloatingModel& fm = robot.floating(stance);
    const ChainModel& ch = fm.chain();
    for (int n = 0; n < 20; ++n) {
      const FloatingState s = testing::randomFloatingState(rng, stance);
      const Vec7 q = s.q(), v = s.v();
      Mat7 M = Mat7::Zero();
      for (int i = 0; i < 5; ++i) {
        Mat27 J;
        for (int j = 0; j < 7; ++j) {
          Vec7 a = q, b = q;
          a(j) += kFdStep;
          b(j) -= kFdStep;
          J.col(j) = (linkCom(ch, a, i) - linkCom(ch, b, i)) / (2 * kFdStep);
        }
        M += ch.params().m[i] * J.transpose() * J;
        M(2 + i, 2 + i) += ch.params().I[i];
      }
      EXPECT_LT((M - fm.massMatrix(s.theta)).cwiseAbs().maxCoeff(), 1e-7);
      // h = Ṁq̇ − ½∂(q̇ᵀMq̇)/∂q + ∂V/∂q.
      auto Mq = [&](const Vec7& qq) { return fm.massMatrix(qq.tail<5>()); };
      auto V = [&](const Vec7& qq) {
        FloatingState x = s;
        x.setQ(qq);
        return fm.potentialEnergyWorld(x);
      };
      const Mat7 Mdot = (Mq(q + kFdStep * v) - Mq(q - kFdStep * v)) / (2 * kFdStep);
      Vec7 h = Mdot * v;
      for (int j = 0; j < 7; ++j) {
        Vec7 a = q, b = q;
        a(j) += kFdStep;
        b(j) -= kFdStep;
        h(j) += -0.5 * (v.dot(Mq(a) * v) - v.dot(Mq(b) * v)) / (2 * kFdStep) + (V(a) - V(b)) / (2 * kFdStep);
      }
      EXPECT_LT((h - fm.bias(s.theta, s.dtheta)).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST_P(Floating, ZetaIsAngularMomentumAboutPinnedFoot) {
  const FloatingModel& fm = robot.floating(Leg::kLeft);
  for (int n = 0; n < 20; ++n) {
    FloatingState s = testing::randomFloatingState(rng, Leg::kLeft);
    s.v_W_base.setZero();
    EXPECT_NEAR(fm.angularMomentumAbout(s, s.p_W_base), fm.chain().zeta(s.theta, s.dtheta),
                1e-12);
  }
}

TEST_P(Floating, RelabelTwiceIsIdentity) {
  for (Leg stance : {Leg::kLeft, Leg::kRight}) {
    const FloatingState s = testing::randomFloatingState(rng, stance);
    const FloatingState r = relabel(s, robot);
    EXPECT_EQ(r.stance, other(stance));
    const FloatingState rr = relabel(r, robot);
    EXPECT_EQ(rr.stance, stance);
    EXPECT_LT((rr.q() - s.q()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((rr.v() - s.v()).cwiseAbs().maxCoeff(), 1e-12);
    // The same physical robot: identical energy and COM under both labels.
    EXPECT_NEAR(robot.floating(r.stance).kineticEnergy(r),
                robot.floating(stance).kineticEnergy(s), 1e-9);
    EXPECT_LT((robot.floating(r.stance).comPosition(r) - robot.floating(stance).comPosition(s))
                  .norm(), 1e-12);
  }
}

TEST_P(Floating, ImpactConservesMomentumAboutImpactPointAndStopsNewStanceFoot) {
  for (int n = 0; n < 50; ++n) {
    const Leg stance = n % 2 ? Leg::kRight : Leg::kLeft;
    FloatingState pre = testing::randomFloatingState(rng, stance);
    pre.v_W_base.setZero();  // stance foot pinned before impact
    const FloatingModel& fm_pre = robot.floating(stance);
    const Vec2 p_impact = fm_pre.swingFootPosition(pre);
    const double L_pre = fm_pre.angularMomentumAbout(pre, p_impact);
    const ImpactResult res = rigidImpact(pre, robot);
    const FloatingModel& fm_post = robot.floating(res.post.stance);
    EXPECT_LT(res.post.v_W_base.norm(), 1e-10);  // H1: plastic, new foot at rest
    EXPECT_LT((res.post.p_W_base - p_impact).norm(), 1e-14);
    // Angular momentum about the impact point (the impulse's line of action)
    // is conserved; 1e-9 is ~1000× the round-off of the 9×9 solve.
    EXPECT_NEAR(fm_post.angularMomentumAbout(res.post, p_impact), L_pre,
                1e-9 * std::max(1.0, std::abs(L_pre)));
    // ζ of the new chain about its (now pinned) base equals the same number.
    EXPECT_NEAR(fm_post.chain().zeta(res.post.theta, res.post.dtheta), L_pre,
                1e-9 * std::max(1.0, std::abs(L_pre)));
    // Plastic impact dissipates energy.
    EXPECT_LE(fm_post.kineticEnergy(res.post), fm_pre.kineticEnergy(pre) + 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(BothParameterSets, Floating, ::testing::Values("muwu2004", "dehghani"));

}  // namespace
}  // namespace fivelink::model
