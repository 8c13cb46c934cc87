#include "gait/timescale/gait_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "gait/report_value.h"

#include "model/impact.h"

namespace fivelink::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 5-point Gauss–Legendre on [-1, 1] (exact for degree 9).
constexpr double kGlNodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831,
                                -0.9061798459386640, 0.9061798459386640};
constexpr double kGlWeights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                  0.2369268850561891, 0.2369268850561891};

/// Composite Simpson over samples f_0..f_N on a uniform grid of step h (N even).
template <class F>
double simpson(int n, double h, F&& f) {
  double acc = f(0) + f(n);
  for (int k = 1; k < n; ++k) acc += (k % 2 ? 4.0 : 2.0) * f(k);
  return acc * h / 3.0;
}

}  // namespace

void AnalysisOptions::validate() const {
  if (!(panels >= 4 && panels <= 100000 && panels % 2 == 0)) {
    throw std::invalid_argument(
        fmt::format("gait analysis: panels = {} is outside [4, 100000] or odd", panels));
  }
  if (!(mu > 0.0 && mu <= 10.0)) {
    throw std::invalid_argument(fmt::format("gait analysis: mu = {} is outside (0, 10]", mu));
  }
}

void phi2OnGrid(const GaitDynamics& dyn, int panels, std::vector<double>& out) {
  out.assign(panels + 1, 0.0);
  const double h = 1.0 / panels;
  double acc = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double mid = (k + 0.5) * h;
    double panel = 0.0;
    for (int j = 0; j < 5; ++j) panel += kGlWeights[j] * dyn.phi2Integrand(mid + 0.5 * h * kGlNodes[j]);
    acc += 0.5 * h * panel;
    out[k + 1] = acc;
  }
}

GaitAnalysis analyzeGait(const model::FiveLinkModel& model, const TimeScaleTrajectory& traj,
                         const AnalysisOptions& options, model::Leg stance) {
  options.validate();
  const int n = options.panels;
  const double h = 1.0 / n;
  const double mu = options.mu;
  GaitDynamics dyn(model, traj, stance);
  GaitAnalysis a;

  std::vector<double> phi2, phi2_half;
  phi2OnGrid(dyn, n, phi2);
  phi2OnGrid(dyn, n / 2, phi2_half);
  a.phi2_1 = phi2[n];
  a.phi2_1_error = std::abs(phi2[n] - phi2_half[n / 2]);
  a.phi2_max = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n; ++k) {
    if (phi2[k] > a.phi2_max) {
      a.phi2_max = phi2[k];
      a.s_phi2_max = k * h;
    }
  }
  a.delta_zeta = dyn.deltaZeta();
  a.delta_zeta_sq = a.delta_zeta * a.delta_zeta;

  a.map.delta_zeta_sq = a.delta_zeta_sq;
  a.map.phi2_1 = a.phi2_1;
  a.map.phi2_max = a.phi2_max;

  // Samples and the friction/lift-off interval in η (eq. 31): F is affine in η.
  a.samples.resize(n + 1);
  double eta_lo = -std::numeric_limits<double>::infinity();
  double eta_hi = std::numeric_limits<double>::infinity();
  auto require_positive = [&](double c0, double c1) {  // c0 + η c1 > 0
    if (c1 > 0.0) {
      eta_lo = std::max(eta_lo, -c0 / c1);
    } else if (c1 < 0.0) {
      eta_hi = std::min(eta_hi, -c0 / c1);
    } else if (!(c0 > 0.0)) {
      eta_lo = std::numeric_limits<double>::infinity();
    }
  };
  for (int k = 0; k <= n; ++k) {
    GaitSample& smp = a.samples[k];
    smp.geo = dyn.geometry(k * h);
    smp.phi2 = phi2[k];
    const double b2 = smp.geo.bdq * smp.geo.bdq;
    const Vec2 f0 = dyn.point(smp.geo, -phi2[k] / b2).force;
    const Vec2 f1 = dyn.point(smp.geo, (a.delta_zeta_sq - phi2[k]) / b2).force - f0;
    smp.force_eta0 = f0;
    smp.force_eta1 = f1;
    require_positive(f0.y(), f1.y());
    require_positive(mu * f0.y() - f0.x(), mu * f1.y() - f1.x());
    require_positive(mu * f0.y() + f0.x(), mu * f1.y() + f1.x());
  }
  a.map.friction_eta_lo = eta_lo;
  a.map.friction_eta_hi = eta_hi;
  a.domain_lo = a.map.domainLo();
  a.domain_hi = a.map.domainHi();
  a.stable = a.map.stable();

  // Geometry-only margins.
  a.forward_margin = std::numeric_limits<double>::infinity();
  a.min_interior_clearance = std::numeric_limits<double>::infinity();
  a.peak_clearance = -std::numeric_limits<double>::infinity();
  a.min_knee_flexion = std::numeric_limits<double>::infinity();
  a.max_knee_flexion = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n; ++k) {
    const GaitGeometry& g = a.samples[k].geo;
    a.forward_margin = std::min(a.forward_margin, g.bdq);
    const double y = g.swing_foot.y();
    if (k > 0 && k < n) a.min_interior_clearance = std::min(a.min_interior_clearance, y);
    if (y > a.peak_clearance) {
      a.peak_clearance = y;
      a.s_peak_clearance = k * h;
    }
    const double knee_st = g.traj.q(0) - g.traj.q(1);
    const double knee_sw = g.traj.q(4) - g.traj.q(3);
    a.min_knee_flexion = std::min({a.min_knee_flexion, knee_st, knee_sw});
    a.max_knee_flexion = std::max({a.max_knee_flexion, knee_st, knee_sw});
  }

  // Periodicity: q(0) = E q(1) + d and q'(0)ṡ0 ∥ EΔq'(1)ṡ1.
  const Vec5 q0 = traj.q(0.0), q1 = traj.q(1.0), dq0 = traj.dq(0.0);
  a.relabel_residual =
      (q0 - (model::relabelMatrix() * q1 + model::relabelOffset())).cwiseAbs().maxCoeff();

  a.eta_star = a.map.fixedPoint();
  if (!(std::isfinite(a.eta_star) && a.eta_star > 0.0)) a.eta_star = kNaN;
  const double eta = std::isfinite(options.eta) ? options.eta : a.eta_star;
  if (!std::isfinite(eta)) {
    a.zeta0_star = a.zeta1_star = a.sdot0 = a.sdot1 = a.step_time = kNaN;
    a.domain_margin = a.max_friction_ratio = a.min_normal_force = a.max_normal_force = kNaN;
    a.work = a.actuator_work = a.max_abs_torque = a.impact_velocity_residual = kNaN;
    a.impact_friction_ratio = a.liftoff_velocity = kNaN;
    a.eta_star_in_domain = false;
    return a;
  }
  a.eta_star_in_domain = std::isfinite(a.eta_star) && a.map.inDomain(a.eta_star);
  a.domain_margin = a.map.zetaSqMargin(eta);
  const double zeta0_sq = a.delta_zeta_sq * eta;
  a.zeta0_star = std::sqrt(zeta0_sq);
  a.zeta1_star = std::sqrt(eta);

  a.max_friction_ratio = 0.0;
  a.min_normal_force = std::numeric_limits<double>::infinity();
  a.max_normal_force = -std::numeric_limits<double>::infinity();
  a.max_abs_torque = 0.0;
  for (int k = 0; k <= n; ++k) {
    GaitSample& smp = a.samples[k];
    const double zsq = zeta0_sq - smp.phi2;
    smp.zeta = zsq > 0.0 ? std::sqrt(zsq) : kNaN;
    smp.dyn = dyn.point(smp.geo, zsq / (smp.geo.bdq * smp.geo.bdq));
    const Vec2 f = smp.dyn.force;
    a.min_normal_force = std::min(a.min_normal_force, f.y());
    a.max_normal_force = std::max(a.max_normal_force, f.y());
    a.max_friction_ratio = std::max(a.max_friction_ratio,
                                    f.y() > 0.0 ? std::abs(f.x()) / f.y()
                                                : std::numeric_limits<double>::infinity());
    a.max_abs_torque = std::max(a.max_abs_torque, smp.dyn.u.cwiseAbs().maxCoeff());
  }
  a.sdot0 = a.zeta0_star / a.samples.front().geo.bdq;
  a.sdot1 = a.zeta1_star / a.samples.back().geo.bdq;
  a.work = simpson(n, h, [&](int k) { return std::abs(a.samples[k].dyn.power_per_s); });
  a.actuator_work = simpson(n, h, [&](int k) { return a.samples[k].dyn.actuator_power_per_s; });
  a.step_time = simpson(n, h, [&](int k) { return 1.0 / std::sqrt(a.samples[k].dyn.sdot_sq); });

  {
    model::FloatingState pre;
    pre.stance = stance;
    pre.theta = q1;
    pre.dtheta = traj.dq(1.0) * a.sdot1;
    a.impact_impulse = model::rigidImpact(pre, model).impulse;
    a.impact_friction_ratio = a.impact_impulse.y() > 0.0
                                  ? std::abs(a.impact_impulse.x()) / a.impact_impulse.y()
                                  : std::numeric_limits<double>::infinity();
    a.liftoff_velocity = (dyn.chain().swingFootJacobian(q0) * dq0).y() * a.sdot0;
  }
  const Vec5 post = dyn.impactVelocityPerSdot() * a.sdot1;
  a.impact_velocity_residual = (dq0 * a.sdot0 - post).cwiseAbs().maxCoeff() /
                               post.cwiseAbs().maxCoeff();
  return a;
}

std::vector<std::string> gaitFailures(const GaitAnalysis& a, double mu) {
  std::vector<std::string> f;
  auto check = [&](bool ok, std::string msg) {
    if (!ok) f.push_back(std::move(msg));
  };
  check(a.stable, fmt::format("unstable: delta_zeta_sq = {:.6g} is not < 1", a.delta_zeta_sq));
  check(std::isfinite(a.eta_star) && a.eta_star > 0.0,
        fmt::format("no periodic orbit: eta* = {:.6g} (phi2(1) = {:.6g} must be < 0)",
                    a.eta_star, a.phi2_1));
  check(a.eta_star_in_domain,
        fmt::format("eta* = {:.6g} is outside the domain D_p = ({:.6g}, {:.6g})", a.eta_star,
                    a.domain_lo, a.domain_hi));
  check(a.max_friction_ratio < mu,
        fmt::format("slip: max |Ft|/Fn = {} is not < mu = {}", ratioText(a.max_friction_ratio, "{:.6g}"), mu));
  check(a.min_normal_force > 0.0,
        fmt::format("lift-off: min Fn = {:.6g} N is not > 0", a.min_normal_force));
  check(a.forward_margin > 0.0,
        fmt::format("eq. 14: min B_perp D q' = {:.6g} is not > 0", a.forward_margin));
  check(a.min_interior_clearance > 0.0,
        fmt::format("swing foot touches the ground inside (0,1): min height {:.6g} m",
                    a.min_interior_clearance));
  check(a.min_knee_flexion > 0.0 && a.max_knee_flexion < std::numbers::pi,
        fmt::format("knee flexion range [{:.6g}, {:.6g}] rad is not inside (0, pi)",
                    a.min_knee_flexion, a.max_knee_flexion));
  check(a.impact_friction_ratio < mu,
        fmt::format("foot slips at impact: |impulse_t|/impulse_n = {} is not < mu = {}",
                    ratioText(a.impact_friction_ratio, "{:.6g}"), mu));
  check(a.liftoff_velocity > 0.0,
        fmt::format("old stance foot does not lift off: vertical velocity {:.6g} m/s after impact",
                    a.liftoff_velocity));
  check(a.relabel_residual < 1e-6,
        fmt::format("q(0) != E q(1) + d: residual {:.3g} rad", a.relabel_residual));
  check(a.impact_velocity_residual < 1e-6,
        fmt::format("q'(0) sdot0 != E Delta q'(1) sdot1: relative residual {:.3g}",
                    a.impact_velocity_residual));
  return f;
}

}  // namespace fivelink::gait
