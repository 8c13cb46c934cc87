// The HZD output law and the restricted Poincaré map against the analytic
// hybrid simulation of the full model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hybrid/hzd_hybrid_sim.h"
#include "controllers/walking/hzd_output_law.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "hzd_fixture.h"

namespace fivelink::controllers {
namespace {

using gait::testing::FittedHzd;
using gait::testing::fittedDehghani;
using gait::testing::fittedRabbit;

/// The manifold state at θ⁺ with σ = sigma.
model::ChainState onManifold(const FittedHzd& f, double sigma) {
  const gait::TrajectoryPoint p = f.gait.manifold(f.gait.thetaPlus());
  const double inertia = (f.model.chain(f.source.stance).massMatrix(p.q) * p.dq).sum();
  return {p.q, p.dq * (sigma / inertia)};
}

TEST(HzdOutputLaw, ClosedLoopOutputsObeyThePdLaw) {
  // Off the manifold, the plant's q̈ under the law gives ÿ = −K_P y/ε² − K_D ẏ/ε.
  // ÿ by a central difference of ẏ along the exact flow (step 1e-6 s:
  // truncation ~1e-12 · |y'''|, round-off ~1e-16/1e-6): 1e-5 of the terms' size.
  const FittedHzd& f = fittedRabbit();
  const HzdGains gains{1.0, 2.0, 0.05};
  const HzdOutputLaw law(f.model, f.gait, gains);
  const model::ChainModel& chain = f.model.chain(model::Leg::kLeft);
  model::ChainState x = onManifold(f, 1.0);
  x.theta += model::Vec5(0.02, -0.01, 0.03, 0.01, -0.02);
  x.dtheta += model::Vec5(0.1, 0.2, -0.1, 0.3, 0.1);
  const model::Mat5 S = model::jointTorqueMap();
  auto flow = [&](const model::ChainState& s) {
    return chain.forwardDynamics(s.theta, s.dtheta, S * law.step(s, model::Leg::kLeft).tau_joint);
  };
  const double h = 1e-6;
  const model::Vec5 acc = flow(x);
  const model::ChainState lo{x.theta - h * x.dtheta + 0.5 * h * h * acc, x.dtheta - h * acc};
  const model::ChainState hi{x.theta + h * x.dtheta + 0.5 * h * h * acc, x.dtheta + h * acc};
  const HzdCommand c = law.step(x, model::Leg::kLeft);
  const gait::Vec4 yddot =
      (f.gait.outputRate(hi.theta, hi.dtheta) - f.gait.outputRate(lo.theta, lo.dtheta)) / (2 * h);
  const gait::Vec4 v = -gains.kp / (gains.epsilon * gains.epsilon) * c.y - gains.kd / gains.epsilon * c.dy;
  EXPECT_LT((yddot - v).cwiseAbs().maxCoeff(), 1e-5 * v.cwiseAbs().maxCoeff()) << (yddot - v).transpose();
  EXPECT_EQ(c.tau_joint(0), 0.0);
}

TEST(HzdOutputLaw, SaturatesAtTheTorqueLimit) {
  const FittedHzd& f = fittedRabbit();
  const HzdOutputLaw law(f.model, f.gait, {}, 5.0);
  model::ChainState x = onManifold(f, 1.0);
  x.theta(2) += 0.2;  // a torso error that asks for far more than 5 N·m
  const HzdCommand c = law.step(x, model::Leg::kLeft);
  EXPECT_TRUE(c.saturated);
  EXPECT_LE(c.tau_joint.cwiseAbs().maxCoeff(), 5.0);
  EXPECT_EQ(c.tau_joint.cwiseAbs().maxCoeff(), 5.0);
}

TEST(HzdPoincare, MapAgreesWithTheHybridSimulation) {
  // Started on the manifold, the full model under the exact-model law stays on
  // it, and ζ2⁻ per step follows ρ(ζ2⁻) = δ²ζ2⁻ − V_zero(θ⁻). RK4 at 0.5 ms and
  // the 1e-15 s touchdown bisection keep the difference near 1e-10 relative
  // (observed 6e-11 .. 5e-10 for both gaits); 1e-4 is the bound the method is
  // held to, still far below a wrong δ or V_zero (a 1 % error in either shows).
  for (const FittedHzd* f : {&fittedRabbit(), &fittedDehghani()}) {
    const gait::HzdAnalysis a = gait::analyzeHzdGait(f->model, f->gait, f->source.stance, {400, f->source.mu});
    ASSERT_TRUE(a.exists && a.stable) << f->source.robot.name;
    const HzdOutputLaw law(f->model, f->gait);
    HzdSimOptions opt;
    opt.dt = 5e-4;
    opt.steps = 6;
    // From the fixed point: every step returns to it.
    const HzdSimResult at = simulateHzd(f->model, law, onManifold(*f, a.sigma_plus_star), f->source.stance, opt);
    ASSERT_TRUE(at.ok) << at.failure;
    double worst_star = 0.0, worst_d2 = 0.0, worst_seq = 0.0;
    for (const HzdSimStep& s : at.steps) {
      const double z2 = 0.5 * s.zeta_minus * s.zeta_minus;
      worst_star = std::max(worst_star, std::abs(z2 / a.zeta2_minus_star - 1.0));
      EXPECT_NEAR(z2, a.zeta2_minus_star, 1e-4 * a.zeta2_minus_star) << f->source.robot.name;
      EXPECT_NEAR(s.s_at_impact, 1.0, 1e-6);
      EXPECT_LT(s.max_abs_error, 1e-6);
    }
    // From 0.8 σ⁺*: δ² per impact and the ζ2⁻ sequence.
    const HzdSimResult from = simulateHzd(f->model, law, onManifold(*f, 0.8 * a.sigma_plus_star),
                                          f->source.stance, opt);
    ASSERT_TRUE(from.ok) << from.failure;
    double z2_plus = 0.5 * std::pow(0.8 * a.sigma_plus_star, 2);
    for (size_t k = 0; k < from.steps.size(); ++k) {
      const HzdSimStep& s = from.steps[k];
      const double z2_minus = z2_plus - a.v_zero_minus;  // the map's prediction
      EXPECT_NEAR(0.5 * s.zeta_minus * s.zeta_minus, z2_minus, 1e-4 * z2_minus) << "step " << k;
      worst_seq = std::max(worst_seq, std::abs(0.5 * s.zeta_minus * s.zeta_minus / z2_minus - 1.0));
      const double d2 = std::pow(from.zeta_after[k] / s.zeta_minus, 2);
      worst_d2 = std::max(worst_d2, std::abs(d2 / a.delta_sq_zero - 1.0));
      EXPECT_NEAR(d2, a.delta_sq_zero, 1e-4 * a.delta_sq_zero) << "step " << k;
      z2_plus = a.delta_sq_zero * z2_minus;
    }
    std::printf("%s: delta^2_zero %.6f, zeta2-* %.4f; sim vs map (relative): fixed point %.2e, delta^2 %.2e, "
                "sequence from 0.8 %.2e\n",
                f->source.robot.name.c_str(), a.delta_sq_zero, a.zeta2_minus_star, worst_star, worst_d2, worst_seq);
  }
}

}  // namespace
}  // namespace fivelink::controllers
