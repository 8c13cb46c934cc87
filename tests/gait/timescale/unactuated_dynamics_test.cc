// ζ dynamics along the committed gait (seed 002 eqs. 7–15, 23–29, 33).
#include <gtest/gtest.h>

#include <cmath>

#include "gait/timescale/gait_dynamics.h"
#include "gait/gait_fixture.h"
#include "model/impact.h"

namespace fivelink::gait {
namespace {

using testing::committed;

/// (s, ṡ, ζ) integrated in time with the exact time-scaling s̈ of eq. (27)
/// and ζ̇ = −φ1(q(s)) (eq. 7); returns ζ(s = 1), the last step cut by
/// bisection so that s = 1 to 1e-14.
double integrateZetaToImpact(const GaitDynamics& dyn, double zeta0, double dt) {
  using V3 = Eigen::Vector3d;
  auto f = [&](const V3& x) {
    const GaitGeometry g = dyn.geometry(x(0));
    const GaitPoint p = dyn.point(g, x(1) * x(1));
    return V3(x(1), p.sddot, -g.phi1);
  };
  auto rk4 = [&](const V3& x, double h) {
    const V3 k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    return V3(x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4));
  };
  V3 x(0.0, zeta0 / dyn.geometry(0.0).bdq, zeta0);
  for (int it = 0; it < 1000000; ++it) {
    const V3 xn = rk4(x, dt);
    if (xn(0) >= 1.0) {
      double lo = 0.0, hi = dt;
      for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (rk4(x, mid)(0) < 1.0 ? lo : hi) = mid;
      }
      return rk4(x, hi)(2);
    }
    x = xn;
  }
  ADD_FAILURE() << "s never reached 1";
  return NAN;
}

TEST(UnactuatedDynamics, Phi2QuadratureMatchesTimeIntegrationOfZetaDot) {
  const auto& g = committed();
  const GaitDynamics dyn(g.model, g.file.trajectory);
  const double zeta0 = g.analysis.zeta0_star;
  const double zeta1 = integrateZetaToImpact(dyn, zeta0, 1e-4);
  const double phi2_rk4 = zeta0 * zeta0 - zeta1 * zeta1;
  // Bound 1e-6 relative; observed 7e-13 (RK4 at dt = 1e-4, GL5 on 200 panels).
  EXPECT_NEAR(phi2_rk4 / g.analysis.phi2_1, 1.0, 1e-6)
      << "rk4 " << phi2_rk4 << " quadrature " << g.analysis.phi2_1;
  // Quadrature error estimate (N vs N/2 panels) is far below that.
  EXPECT_LT(g.analysis.phi2_1_error, 1e-8 * std::abs(g.analysis.phi2_1));
}

TEST(UnactuatedDynamics, SddotIsHalfTheSlopeOfSdotSquared) {
  // Eq. (27) vs eq. (26): d(ṡ²)/ds = 2 s̈. Central differences on the
  // 200-panel grid (h = 5e-3): truncation ~h²·(ṡ²)''', 2.6e-3 of max |2s̈| observed.
  const auto& s = committed().analysis.samples;
  double worst = 0.0, scale = 0.0;
  for (size_t k = 1; k + 1 < s.size(); ++k) {
    const double h = s[k + 1].geo.s - s[k - 1].geo.s;
    const double slope = (s[k + 1].dyn.sdot_sq - s[k - 1].dyn.sdot_sq) / h;
    worst = std::max(worst, std::abs(slope - 2.0 * s[k].dyn.sddot));
    scale = std::max(scale, std::abs(2.0 * s[k].dyn.sddot));
  }
  EXPECT_LT(worst, 1e-2 * scale);
}

TEST(UnactuatedDynamics, TorquesHaveNoAnkleComponentAndForcesMatchFloatingModel) {
  const auto& g = committed();
  const model::FloatingModel& fm = g.model.floating(model::Leg::kLeft);
  const model::Mat5 S = model::jointTorqueMap();
  for (size_t k = 0; k < g.analysis.samples.size(); k += 20) {
    const GaitSample& smp = g.analysis.samples[k];
    // B⊥τ_gen = 0 by construction of s̈: round-off 6e-14 N·m observed.
    EXPECT_NEAR(smp.dyn.tau_gen.sum(), 0.0, 1e-12);
    Vec5 u5;
    u5 << 0.0, smp.dyn.u;
    EXPECT_LT((S * u5 - smp.dyn.tau_gen).norm(), 1e-11);
    // Ground reaction from the 7-DOF model with the base held: rows x, y of
    // M q̈ + h with q̈ = (0, 0, θ̈) (a different code path than eq. 23–29).
    const double sdot = std::sqrt(smp.dyn.sdot_sq);
    model::Vec7 qdd;
    qdd << 0.0, 0.0, smp.dyn.ddtheta;
    const model::Vec7 Q = fm.massMatrix(smp.geo.traj.q) * qdd +
                          fm.bias(smp.geo.traj.q, smp.geo.traj.dq * sdot);
    // Both are exact; round-off 6e-14 N on ~150 N observed.
    EXPECT_NEAR(Q(0), smp.dyn.force.x(), 1e-11);
    EXPECT_NEAR(Q(1), smp.dyn.force.y(), 1e-11);
  }
}

TEST(UnactuatedDynamics, DeltaZetaIsAngularMomentumTransfer) {
  // Angular momentum about the new stance foot is conserved through the
  // impact (impulse acts there), so Δζ = L_new-foot(pre) / L_old-foot(pre).
  const auto& g = committed();
  model::FloatingState pre;
  pre.stance = model::Leg::kLeft;
  pre.theta = g.file.trajectory.q(1.0);
  pre.dtheta = g.file.trajectory.dq(1.0);
  const model::FloatingModel& fm = g.model.floating(model::Leg::kLeft);
  const double about_new = fm.angularMomentumAbout(pre, fm.swingFootPosition(pre));
  const double about_old = fm.angularMomentumAbout(pre, model::Vec2::Zero());
  // Exact identity; round-off 7e-16 observed.
  EXPECT_NEAR(g.analysis.delta_zeta, about_new / about_old, 1e-13);
  EXPECT_GT(g.analysis.delta_zeta, 0.0);
  EXPECT_LT(g.analysis.delta_zeta, 1.0);
}

}  // namespace
}  // namespace fivelink::gait
