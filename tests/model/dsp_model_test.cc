// Seed 000 eqs. (1)–(13): the reduced DSP model against the full constrained
// system (KKT form of (2)), finite differences, and the floating 7-DOF model.
#include <cmath>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dsp_fixtures.h"
#include "gait/dsp/dsp_reference.h"
#include "model/floating_model.h"

namespace fivelink {
namespace {

using model::DspModel;
using model::Vec2;
using model::Vec3;
using model::Vec5;
namespace ft = fivelink::testing;

constexpr double kH = 1e-6;  // finite-difference step (rad, s)

// A constraint-consistent random state: p in the DSP workspace, ṗ, and
// θ = IK(p), θ̇ = [R; J]⁻¹[ṗ; 0]. Also a random T (N·m).
struct RandomDsp {
  Vec5 theta, dtheta, T;
};
RandomDsp randomDspState(const DspModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-0.46, -0.22), y(0.40, 0.49), th(-0.25, 0.25),
      v(-1.5, 1.5), tq(-60.0, 60.0);
  RandomDsp s;
  Vec3 p;
  // Rejection: keep both knees bent by ≥ ~12° (1.5 cm short of full reach).
  do {
    p = Vec3(x(rng), y(rng), th(rng));
  } while ((m.hipToFootDistances(p.head<2>()) - Vec2(m.leadLegLength(), m.rearLegLength()))
               .maxCoeff() > -0.015);
  s.theta = m.inverseKinematics(p);
  s.dtheta = m.dthetaFromDp(s.theta, Vec3(v(rng), v(rng), v(rng)));
  for (int i = 0; i < 5; ++i) s.T(i) = tq(rng);
  return s;
}

class DspModelTest : public ::testing::TestWithParam<bool> {
 protected:
  // Param: false = true model, true = seed §IV mismatch (+40 % inertia, +10 % dimensions).
  DspModel m = GetParam() ? ft::muwuDsp(ft::uniformMismatch(0.4, 0.1)) : ft::muwuDsp();
  std::mt19937 rng{20040630};
};

TEST_P(DspModelTest, InverseKinematicsRoundTripAndKneesBentForward) {
  for (int n = 0; n < 200; ++n) {
    const RandomDsp s = randomDspState(m, rng);
    const Vec3 p = m.p(s.theta);
    // Round trip of closed-form trigonometry: observed ~1e-16.
    EXPECT_LT((m.inverseKinematics(p) - s.theta).norm(), 1e-12);
    EXPECT_LT(m.phi(s.theta).norm(), 1e-12);
    // Engine knee angles θ1 − θ2 and θ5 − θ4 are positive (physical bend).
    EXPECT_GT(s.theta(0) - s.theta(1), 0.0);
    EXPECT_GT(s.theta(4) - s.theta(3), 0.0);
    // Constraint-consistent velocity: J θ̇ = 0 and R θ̇ = ṗ (observed ~1e-16).
    EXPECT_LT((m.J(s.theta) * s.dtheta).norm(), 1e-12);
  }
}

TEST_P(DspModelTest, InverseKinematicsRejectsUnreachableHip) {
  EXPECT_THROW(m.inverseKinematics(Vec3(-0.34, 0.80, 0.0)), std::runtime_error);
  EXPECT_THROW(m.inverseKinematics(Vec3(0.40, 0.45, 0.0)), std::runtime_error);
}

TEST_P(DspModelTest, JacobiansMatchFiniteDifferences) {
  for (int n = 0; n < 50; ++n) {
    const RandomDsp s = randomDspState(m, rng);
    const model::DspTerms t = m.terms(s.theta, s.dtheta);
    for (int j = 0; j < 5; ++j) {
      Vec5 a = s.theta, b = s.theta;
      a(j) += kH;
      b(j) -= kH;
      // Central differences of smooth trigonometric maps: error ~1e-10.
      EXPECT_LT(((m.p(a) - m.p(b)) / (2 * kH) - t.R.col(j)).norm(), 1e-8);
      EXPECT_LT(((m.phi(a) - m.phi(b)) / (2 * kH) - t.J.col(j)).norm(), 1e-8);
    }
    // Ṙ, J̇ along the motion θ(t) = θ + t θ̇.
    const Vec5 a = s.theta + kH * s.dtheta, b = s.theta - kH * s.dtheta;
    EXPECT_LT(((m.R(a) - m.R(b)) / (2 * kH) - t.Rdot).norm(), 1e-7);
    EXPECT_LT(((m.J(a) - m.J(b)) / (2 * kH) - t.Jdot).norm(), 1e-7);
    EXPECT_LT((t.Rdot * s.dtheta - m.RdotQdot(s.theta, s.dtheta)).norm(), 1e-12);
    EXPECT_LT((t.Jdot * s.dtheta - m.JdotQdot(s.theta, s.dtheta)).norm(), 1e-12);
    // S_a [ṗ; 0] = [Ṙ; J̇] θ̇ for a constraint-consistent θ̇ (eq. 10 ⇔ 9).
    Vec5 pd0;
    pd0 << t.dp, 0.0, 0.0;
    Vec5 bias;
    bias << t.Rdot * s.dtheta, t.Jdot * s.dtheta;
    EXPECT_LT((t.Sa * pd0 - bias).norm(), 1e-10 * (1.0 + bias.norm()));
  }
}

// Seed 000: p̈ from (13) and λ from (12b) equal the direct KKT solution of
// (2) to 1e-9 at random constraint-consistent states with random T.
TEST_P(DspModelTest, ReducedModelMatchesKkt) {
  double worst_ddp = 0.0, worst_lambda = 0.0;
  for (int n = 0; n < 500; ++n) {
    const RandomDsp s = randomDspState(m, rng);
    const model::DspTerms t = m.terms(s.theta, s.dtheta);
    const model::DspKktSolution kkt = m.solveKkt(s.theta, s.dtheta, s.T);
    const Vec3 ddp_kkt = t.R * kkt.ddtheta + t.Rdot * s.dtheta;  // (5)
    const Vec3 ddp = DspModel::ddp(t, s.T);
    const Vec2 lam = DspModel::lambda(t, s.T);
    worst_ddp = std::max(worst_ddp, (ddp - ddp_kkt).cwiseAbs().maxCoeff());
    worst_lambda = std::max(worst_lambda, (lam - kkt.lambda).cwiseAbs().maxCoeff());
    // (12a) with the same λ, and the constraint acceleration (7) of the KKT θ̈.
    const Vec3 ddp_12a = t.Sa.topLeftCorner<3, 3>() * t.dp +
                         t.Sb.topRows<3>() * (s.T - t.H) + t.Sc.topRows<3>() * lam;
    EXPECT_LT((ddp_12a - ddp_kkt).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((t.J * kkt.ddtheta + t.Jdot * s.dtheta).norm(), 1e-9);
  }
  // Tolerance 1e-9; observed ~1e-12 (p̈ ~ 10 m/s², λ ~ 100 N).
  EXPECT_LT(worst_ddp, 1e-9);
  EXPECT_LT(worst_lambda, 1e-9);
  ::testing::Test::RecordProperty("worst_ddp_residual", fmt::format("{:.3e}", worst_ddp));
  ::testing::Test::RecordProperty("worst_lambda_residual", fmt::format("{:.3e}", worst_lambda));
}

// Independent cross-check of both foot forces: the floating 7-DOF model with
// the base acceleration zero must satisfy M q̈ + h = [0; T] + J_bᵀF_lead + J_eᵀλ,
// J_b = [I₂ 0], J_e = [I₂ J] (floating rear-foot Jacobian).
TEST_P(DspModelTest, FootForcesSatisfyFloatingModel) {
  const model::FloatingModel fm(m.chain());
  for (int n = 0; n < 100; ++n) {
    const RandomDsp s = randomDspState(m, rng);
    const model::DspKktSolution kkt = m.solveKkt(s.theta, s.dtheta, s.T);
    const model::DspFootForces F = m.footForces(s.theta, s.dtheta, s.T);
    model::Vec7 qdd, Q = model::Vec7::Zero();
    qdd << 0.0, 0.0, kkt.ddtheta;
    Q.tail<5>() = s.T;
    Q.head<2>() += F.lead;
    Q += fm.swingFootJacobian(s.theta).transpose() * F.rear;
    const model::Vec7 resid = fm.massMatrix(s.theta) * qdd + fm.bias(s.theta, s.dtheta) - Q;
    // Forces ~300 N, torques ~60 N·m; observed residual ~1e-13.
    EXPECT_LT(resid.cwiseAbs().maxCoeff(), 1e-9) << resid.transpose();
  }
}

// [R; J] of seed 000 (13) is invertible across the DSP workspace; the condition
// number over the reference trajectories is reported.
TEST_P(DspModelTest, RJWellConditionedAlongReferences) {
  for (const char* name : {"step", "regulation"}) {
    const auto ref = gait::makeDspReference(name);
    double worst = 0.0;
    for (double t = 0.0; t <= ref->duration() + 1e-12; t += 1e-3) {
      worst = std::max(worst, m.conditionNumber(m.inverseKinematics(ref->at(t).p)));
    }
    fmt::print("cond([R;J]) max along '{}' ({} model): {:.2f}\n", name,
               GetParam() ? "mismatched" : "true", worst);
    ::testing::Test::RecordProperty(fmt::format("cond_{}", name), fmt::format("{:.3f}", worst));
    // Observed 14.5 (step) and 14.1 (regulation); 30 flags a reference that
    // drifts toward a straight knee.
    EXPECT_LT(worst, 30.0);
  }
  // Over the random workspace too (observed < 25).
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    worst = std::max(worst, m.conditionNumber(randomDspState(m, rng).theta));
  }
  EXPECT_LT(worst, 100.0);
}

INSTANTIATE_TEST_SUITE_P(TrueAndMismatched, DspModelTest, ::testing::Bool());

// Estimated legs 10 % short cannot reach the reference hip: the clamped IK
// lowers the hip until each leg spans 98 % of its length.
TEST(DspModelClampedIk, LowersHipIntoReach) {
  const DspModel shortm = ft::muwuDsp(ft::uniformMismatch(0.0, -0.1));
  const Vec3 p(-0.39, 0.48, 0.05);  // step reference start
  EXPECT_THROW(shortm.inverseKinematics(p), std::runtime_error);
  const Vec5 th = shortm.inverseKinematicsClamped(p, 0.98);
  const Vec3 q = shortm.p(th);
  EXPECT_NEAR(q(0), p(0), 1e-12);
  EXPECT_LT(q(1), p(1));
  EXPECT_LT(shortm.phi(th).norm(), 1e-12);
  const Vec2 d = shortm.hipToFootDistances(q.head<2>());
  EXPECT_LE(d(0), 0.98 * shortm.leadLegLength() + 1e-12);
  EXPECT_LE(d(1), 0.98 * shortm.rearLegLength() + 1e-12);
  // Reachable targets are untouched.
  const DspModel m = ft::muwuDsp();
  EXPECT_LT((m.inverseKinematicsClamped(p) - m.inverseKinematics(p)).norm(), 1e-15);
  EXPECT_THROW(m.inverseKinematicsClamped(Vec3(-1.3, 0.3, 0.0)), std::runtime_error);
  EXPECT_THROW(m.inverseKinematicsClamped(p, 1.0), std::invalid_argument);
}

TEST(DspModelArgs, RejectsBadFootOffset) {
  const model::ChainModel ch(
      model::ChainParams::fromPhysical(model::namedParams("muwu2004"), model::Leg::kLeft));
  EXPECT_THROW(DspModel(ch, 0.0), std::invalid_argument);
  EXPECT_THROW(DspModel(ch, -2.0), std::invalid_argument);
  EXPECT_THROW(DspModel(ch, std::nan("")), std::invalid_argument);
  EXPECT_NO_THROW(DspModel(ch, -0.68));
}

}  // namespace
}  // namespace fivelink
