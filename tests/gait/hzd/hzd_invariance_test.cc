// Hybrid invariance of the HZD manifold by construction, and the zero
// dynamics against seed 002's analysis of the same curve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/LU>

#include "gait/timescale/gait_analysis.h"
#include "gait/hzd/hzd_invariance.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "hzd_fixture.h"
#include "model/impact.h"

namespace fivelink::gait {
namespace {

using testing::FittedHzd;
using testing::fittedDehghani;
using testing::fittedRabbit;

/// Post-impact output and rate for the manifold state at θ⁻ with rate θ̇⁻.
std::pair<double, double> afterImpact(const FittedHzd& f, const HzdGait& g, double theta_dot_minus) {
  const TrajectoryPoint p = g.manifold(g.thetaMinus());
  model::FloatingState pre;
  pre.stance = f.source.stance;
  pre.theta = p.q;
  pre.dtheta = p.dq * theta_dot_minus;
  const model::ImpactResult r = model::rigidImpact(pre, f.model);
  return {g.output(r.post.theta).cwiseAbs().maxCoeff(),
          g.outputRate(r.post.theta, r.post.dtheta).cwiseAbs().maxCoeff()};
}

TEST(HzdInvariance, AManifoldStateBeforeImpactIsOnTheManifoldAfterIt) {
  for (const FittedHzd* f : {&fittedRabbit(), &fittedDehghani()}) {
    const HzdGait& g = f->gait;
    // Just before impact: y = 0, ẏ = 0 at θ⁻ for any θ̇⁻ (ẏ⁺ scales with θ̇⁻).
    for (double rate : {0.5, 1.7, 4.0}) {
      const auto [y, dy] = afterImpact(*f, g, rate);
      EXPECT_LT(y, 1e-9) << f->source.robot.name << " rate " << rate;
      EXPECT_LT(dy, 1e-9) << f->source.robot.name << " rate " << rate;
    }
    const HzdImpact imp = manifoldImpact(f->model, g, f->source.stance);
    EXPECT_NEAR(g.phaseOf(g.phase(imp.q_plus)), 0.0, 1e-12);
  }
}

TEST(HzdInvariance, WithoutTheClosureTheImpactLeavesTheManifold) {
  // The check above can fail: move α_1 (or α_{M-1} with α_1 kept) and ẏ⁺ ≠ 0.
  const FittedHzd& f = fittedRabbit();
  HzdGait g = f.gait;
  BezierCoeffs a = g.alpha();
  a(2, 1) += 0.01;
  g.setAlpha(a);
  EXPECT_GT(afterImpact(f, g, 1.0).second, 1e-3);
  g = f.gait;
  a = g.alpha();
  a(0, g.degree() - 1) += 0.01;
  g.setAlpha(a);
  EXPECT_GT(afterImpact(f, g, 1.0).second, 1e-4);
  // ... and closing it again restores invariance.
  g = closeHybridInvariance(f.model, g, f.source.stance);
  EXPECT_LT(afterImpact(f, g, 1.0).second, 1e-9);
}

TEST(HzdInvariance, TheFitKeepsThePreImpactPostureOfTheTimeScaleGait) {
  for (const FittedHzd* f : {&fittedRabbit(), &fittedDehghani()}) {
    const Vec5 q1 = f->source.trajectory.q(1.0);
    EXPECT_LT((f->gait.manifold(f->gait.thetaMinus()).q - q1).cwiseAbs().maxCoeff(), 1e-12);
    // The fit follows the time-scale curve: within 0.02 rad everywhere
    // (observed 5.9e-3 rad RABBIT, 1.3e-2 rad dehghani at degree 6; a fit
    // that lost the curve, e.g. a wrong phase normalisation, is off by 0.1 rad).
    double worst = 0.0;
    for (int k = 0; k <= 50; ++k) {
      const Vec5 q = f->source.trajectory.q(k / 50.0);
      worst = std::max(worst, f->gait.output(q).cwiseAbs().maxCoeff());
    }
    std::printf("%s: the degree-6 fit is within %.2e rad of the time-scale gait\n", f->source.robot.name.c_str(),
                worst);
    EXPECT_LT(worst, 0.02) << f->source.robot.name;
  }
}

/// The manifold curve of a degree-5 HZD gait as a quintic in s (exact: q(s) is
/// a polynomial of degree 5), by interpolation at six points.
TimeScaleTrajectory asQuintic(const HzdGait& g) {
  Eigen::Matrix<double, 6, 6> V;
  Eigen::Matrix<double, 6, 5> Q;
  for (int i = 0; i < 6; ++i) {
    const double s = 0.5 - 0.5 * std::cos(M_PI * i / 5.0);
    for (int k = 0; k < 6; ++k) V(i, k) = std::pow(s, k);
    Q.row(i) = g.manifold(g.thetaPlus() + s * g.thetaSpan()).q.transpose();
  }
  const Eigen::Matrix<double, 6, 5> a = V.fullPivLu().solve(Q);
  return TimeScaleTrajectory(a.transpose());
}

TEST(HzdZeroDynamics, EqualsSeed002AnalysisOfTheSameCurve) {
  // Two independent computations of one map: V_zero in θ (this code) and φ2 in
  // s (gait_analysis.h) on the same curve give V_zero(θ⁻) = φ2(1)/2 and
  // δ²_zero = Δζ². Both quadratures converge to ~1e-12; 1e-8 relative leaves
  // room for the interpolation's conditioning.
  for (const char* name : {"rabbit_step031", "dehghani_step035"}) {
    const FittedHzd f(name, 5);
    const HzdAnalysis z = analyzeHzdGait(f.model, f.gait, f.source.stance, {200, f.source.mu});
    const GaitAnalysis s = analyzeGait(f.model, asQuintic(f.gait), {200, f.source.mu}, f.source.stance);
    EXPECT_NEAR(z.delta_sq_zero, s.delta_zeta_sq, 1e-8 * s.delta_zeta_sq) << name;
    EXPECT_NEAR(2.0 * z.v_zero_minus, s.phi2_1, 1e-8 * std::abs(s.phi2_1)) << name;
    EXPECT_NEAR(2.0 * z.v_max, s.phi2_max, 1e-6 * std::abs(s.phi2_max)) << name;
    EXPECT_NEAR(2.0 * z.zeta2_minus_star, s.eta_star, 1e-8 * s.eta_star) << name;
    EXPECT_NEAR(z.sigma_plus_star, s.zeta0_star, 1e-8 * s.zeta0_star) << name;
    EXPECT_NEAR(z.step_time, s.step_time, 1e-5 * s.step_time) << name;
    EXPECT_NEAR(z.min_normal_force, s.min_normal_force, 1e-6 * s.max_normal_force) << name;
    EXPECT_NEAR(z.impact_friction_ratio, s.impact_friction_ratio, 1e-8) << name;
    EXPECT_NEAR(z.liftoff_velocity, s.liftoff_velocity, 1e-8) << name;
  }
}

TEST(HzdZeroDynamics, FixedPointConditionsAreTheMapsOwn) {
  for (const FittedHzd* f : {&fittedRabbit(), &fittedDehghani()}) {
    const HzdAnalysis a = analyzeHzdGait(f->model, f->gait, f->source.stance, {200, f->source.mu});
    ASSERT_TRUE(a.exists && a.stable) << f->source.robot.name;
    // ρ(ζ2⁻*) = ζ2⁻*, and the stability condition in its two forms agree.
    EXPECT_NEAR(a.delta_sq_zero * a.zeta2_minus_star - a.v_zero_minus, a.zeta2_minus_star,
                1e-12 * a.zeta2_minus_star);
    EXPECT_NEAR(a.stability_margin,
                -(a.delta_sq_zero / (1.0 - a.delta_sq_zero) * a.v_zero_minus + a.v_max), 1e-9);
    EXPECT_LT(a.v_zero_minus, 0.0);
    EXPECT_GE(a.v_max, 0.0);
    EXPECT_LT(a.invariance_residual, 1e-9);
    EXPECT_TRUE(a.star_in_domain);
  }
}

}  // namespace
}  // namespace fivelink::gait
