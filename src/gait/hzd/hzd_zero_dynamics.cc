#include "gait/hzd/hzd_zero_dynamics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

#include "gait/report_value.h"

#include "gait/hzd/hzd_invariance.h"

namespace fivelink::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// 5-point Gauss–Legendre on [-1, 1].
constexpr double kGlNodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                0.9061798459386640};
constexpr double kGlWeights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                  0.2369268850561891, 0.2369268850561891};

/// The integrand of V_zero: I(θ)·B⊥G(q(θ)) = −κ2/κ1.
double vIntegrand(const model::ChainModel& chain, const HzdGait& g, double theta) {
  const TrajectoryPoint p = g.manifold(theta);
  return (chain.massMatrix(p.q) * p.dq).sum() * chain.gravityVector(p.q).sum();
}

/// V_zero on the grid θ⁺ + k(θ⁻ − θ⁺)/n, composite 5-point Gauss–Legendre.
std::vector<double> vOnGrid(const model::ChainModel& chain, const HzdGait& g, int n) {
  std::vector<double> v(n + 1, 0.0);
  const double h = g.thetaSpan() / n;
  for (int k = 0; k < n; ++k) {
    const double mid = g.thetaPlus() + (k + 0.5) * h;
    double panel = 0.0;
    for (int j = 0; j < 5; ++j) panel += kGlWeights[j] * vIntegrand(chain, g, mid + 0.5 * h * kGlNodes[j]);
    v[k + 1] = v[k] + 0.5 * h * panel;
  }
  return v;
}

/// Composite Simpson over samples 0..n (n even) with step |h|.
template <class F>
double simpson(int n, double h, F&& f) {
  double acc = f(0) + f(n);
  for (int k = 1; k < n; ++k) acc += (k % 2 ? 4.0 : 2.0) * f(k);
  return acc * std::abs(h) / 3.0;
}

struct OrbitPoint {
  Eigen::Vector4d u;
  model::Vec2 force;
};

/// Torques and ground reaction on the manifold at one sample for a given θ̇²:
/// B⊥ of the dynamics gives θ̈, then q̈ = λθ̈ + λ'θ̇², τ = Dq̈ + Cq̇ + G.
OrbitPoint orbitPoint(const model::ChainModel& chain, const TrajectoryPoint& p, double thdot_sq,
                      const Eigen::Matrix<double, 4, 5>& s14_pinv) {
  const model::Mat5 D = chain.massMatrix(p.q);
  const Vec5 c_unit = chain.coriolis(p.q, p.dq);  // C(q, λ)λ: C q̇ = θ̇² C(q, λ)λ
  const Vec5 G = chain.gravityVector(p.q);
  const double inertia = (D * p.dq).sum();
  const double thddot = -((D * p.ddq).sum() * thdot_sq + c_unit.sum() * thdot_sq + G.sum()) / inertia;
  const Vec5 qdd = p.dq * thddot + p.ddq * thdot_sq;
  const Vec5 tau = D * qdd + c_unit * thdot_sq + G;
  OrbitPoint o;
  o.u = s14_pinv * tau;
  const double m = chain.totalMass();
  o.force = m * (chain.comJacobian(p.q) * qdd + chain.comJdotQdot(p.q, p.dq) * thdot_sq) +
            model::Vec2(0.0, m * chain.params().gravity);
  return o;
}

}  // namespace

void HzdAnalysisOptions::validate() const {
  if (!(panels >= 4 && panels <= 100000 && panels % 2 == 0))
    throw std::invalid_argument(fmt::format("hzd analysis: panels = {} is outside [4, 100000] or odd", panels));
  if (!(mu > 0.0 && mu <= 10.0))
    throw std::invalid_argument(fmt::format("hzd analysis: mu = {} is outside (0, 10]", mu));
}

HzdAnalysis analyzeHzdGait(const model::FiveLinkModel& model, const HzdGait& g, model::Leg stance,
                           const HzdAnalysisOptions& options) {
  options.validate();
  const int n = options.panels;
  const double h = g.thetaSpan() / n;
  const double dir = g.thetaSpan() > 0.0 ? 1.0 : -1.0;  // sign of θ̇ on the orbit
  const model::ChainModel& chain = model.chain(stance);
  const model::ChainModel& next = model.chain(model::other(stance));
  const Eigen::Matrix<double, 5, 4> s14 = model::jointTorqueMap().rightCols<4>();
  const Eigen::Matrix<double, 4, 5> s14_pinv = (s14.transpose() * s14).inverse() * s14.transpose();
  HzdAnalysis a;

  const std::vector<double> v = vOnGrid(chain, g, n);
  const std::vector<double> v_half = vOnGrid(chain, g, n / 2);
  a.v_zero_minus = v[n];
  a.v_zero_minus_error = std::abs(v[n] - v_half[n / 2]);
  a.v_max = -kInf;
  a.samples.resize(n + 1);
  a.min_inertia = kInf;
  for (int k = 0; k <= n; ++k) {
    HzdSample& smp = a.samples[k];
    smp.theta = g.thetaPlus() + k * h;
    smp.s = static_cast<double>(k) / n;
    const TrajectoryPoint p = g.manifold(smp.theta);
    smp.q = p.q;
    smp.lambda = p.dq;
    smp.inertia = (chain.massMatrix(p.q) * p.dq).sum();
    smp.v_zero = v[k];
    smp.swing_foot = chain.swingFoot(p.q);
    a.min_inertia = std::min(a.min_inertia, smp.inertia * dir);
    if (v[k] > a.v_max) {
      a.v_max = v[k];
      a.theta_v_max = smp.theta;
    }
  }

  // Impact on the manifold, per unit θ̇⁻.
  const HzdImpact imp = manifoldImpact(model, g, stance);
  const double sigma_minus_unit = chain.zeta(imp.q_minus, imp.dq_minus);
  const double sigma_plus_unit = next.zeta(imp.q_plus, imp.dq_plus);
  a.delta_zero = sigma_plus_unit / sigma_minus_unit;
  a.delta_sq_zero = a.delta_zero * a.delta_zero;
  a.stable = a.delta_sq_zero > 0.0 && a.delta_sq_zero < 1.0;
  a.invariance_residual = std::max({std::abs(g.phaseOf(g.phase(imp.q_plus))),
                                    g.output(imp.q_plus).cwiseAbs().maxCoeff(),
                                    g.outputRate(imp.q_plus, imp.dq_plus).cwiseAbs().maxCoeff()});
  a.step_length = chain.swingFoot(imp.q_minus).x();

  // The map and its fixed point.
  a.map.delta_zeta_sq = a.delta_sq_zero;
  a.map.phi2_1 = 2.0 * a.v_zero_minus;
  a.map.phi2_max = 2.0 * a.v_max;
  a.zeta2_minus_star = a.delta_sq_zero != 1.0 ? -a.v_zero_minus / (1.0 - a.delta_sq_zero) : kNaN;
  a.zeta2_plus_star = a.delta_sq_zero * a.zeta2_minus_star;
  a.stability_margin = a.zeta2_plus_star - a.v_max;
  a.exists = std::isfinite(a.zeta2_minus_star) && a.zeta2_minus_star > 0.0 && a.stability_margin > 0.0;
  if (!(std::isfinite(a.zeta2_minus_star) && a.zeta2_minus_star > 0.0)) a.zeta2_minus_star = kNaN;

  // Friction and lift-off bounds on ζ2⁻: θ̇² = 2(δ²ζ2⁻ − V)/I² is affine in ζ2⁻, so is F.
  double lo = -kInf, hi = kInf;
  auto require_positive = [&](double c0, double c1) {  // c0 + ζ2⁻ c1 > 0
    if (c1 > 0.0) lo = std::max(lo, -c0 / c1);
    else if (c1 < 0.0) hi = std::min(hi, -c0 / c1);
    else if (!(c0 > 0.0)) lo = kInf;
  };
  const double mu = options.mu;
  for (int k = 0; k <= n; ++k) {
    const HzdSample& smp = a.samples[k];
    const TrajectoryPoint p{smp.q, smp.lambda, g.manifold(smp.theta).ddq};
    const double i2 = smp.inertia * smp.inertia;
    const model::Vec2 f0 = orbitPoint(chain, p, -2.0 * smp.v_zero / i2, s14_pinv).force;
    const model::Vec2 f1 = orbitPoint(chain, p, 2.0 * (a.delta_sq_zero - smp.v_zero) / i2, s14_pinv).force - f0;
    require_positive(f0.y(), f1.y());
    require_positive(mu * f0.y() - f0.x(), mu * f1.y() - f1.x());
    require_positive(mu * f0.y() + f0.x(), mu * f1.y() + f1.x());
  }
  a.friction_lo = lo;
  a.domain_lo = std::max(lo, a.delta_sq_zero > 0.0 ? a.v_max / a.delta_sq_zero : kInf);
  a.domain_hi = hi;
  a.map.friction_eta_lo = 2.0 * lo;  // the map adds V_max/δ² itself (PoincareMap::domainLo)
  a.map.friction_eta_hi = 2.0 * hi;
  a.star_in_domain = a.exists && a.zeta2_minus_star > a.domain_lo && a.zeta2_minus_star < hi;

  a.min_interior_clearance = kInf;
  a.peak_clearance = -kInf;
  a.min_knee_flexion = kInf;
  a.max_knee_flexion = -kInf;
  for (int k = 0; k <= n; ++k) {
    const HzdSample& smp = a.samples[k];
    if (k > 0 && k < n) a.min_interior_clearance = std::min(a.min_interior_clearance, smp.swing_foot.y());
    a.peak_clearance = std::max(a.peak_clearance, smp.swing_foot.y());
    const double knee_st = smp.q(0) - smp.q(1), knee_sw = smp.q(4) - smp.q(3);
    a.min_knee_flexion = std::min({a.min_knee_flexion, knee_st, knee_sw});
    a.max_knee_flexion = std::max({a.max_knee_flexion, knee_st, knee_sw});
  }

  const double z2m = std::isfinite(options.zeta2_minus) ? options.zeta2_minus : a.zeta2_minus_star;
  if (!(std::isfinite(z2m) && z2m > 0.0)) {
    a.sigma_plus_star = a.sigma_minus_star = a.theta_dot_plus = a.theta_dot_minus = kNaN;
    a.step_time = a.torque_sq_integral = a.cost = a.max_abs_torque = kNaN;
    a.min_normal_force = a.max_normal_force = a.max_friction_ratio = kNaN;
    a.impact_friction_ratio = a.liftoff_velocity = kNaN;
    return a;
  }
  const double z2p = a.delta_sq_zero * z2m;
  a.sigma_minus_star = std::sqrt(2.0 * z2m);
  a.sigma_plus_star = std::sqrt(2.0 * z2p);
  a.max_abs_torque = a.max_friction_ratio = 0.0;
  a.min_normal_force = kInf;
  a.max_normal_force = -kInf;
  for (int k = 0; k <= n; ++k) {
    HzdSample& smp = a.samples[k];
    const double z2 = z2p - smp.v_zero;
    smp.sigma = z2 >= 0.0 ? std::sqrt(2.0 * z2) : kNaN;
    smp.theta_dot = smp.sigma / smp.inertia;
    const TrajectoryPoint p{smp.q, smp.lambda, g.manifold(smp.theta).ddq};
    const OrbitPoint o = orbitPoint(chain, p, 2.0 * z2 / (smp.inertia * smp.inertia), s14_pinv);
    smp.u = o.u;
    smp.force = o.force;
    a.max_abs_torque = std::max(a.max_abs_torque, o.u.cwiseAbs().maxCoeff());
    a.min_normal_force = std::min(a.min_normal_force, o.force.y());
    a.max_normal_force = std::max(a.max_normal_force, o.force.y());
    a.max_friction_ratio =
        std::max(a.max_friction_ratio, o.force.y() > 0.0 ? std::abs(o.force.x()) / o.force.y() : kInf);
  }
  a.theta_dot_plus = a.samples.front().theta_dot;
  a.theta_dot_minus = a.samples.back().theta_dot;
  a.step_time = simpson(n, h, [&](int k) { return 1.0 / std::abs(a.samples[k].theta_dot); });
  a.torque_sq_integral =
      simpson(n, h, [&](int k) { return a.samples[k].u.squaredNorm() / std::abs(a.samples[k].theta_dot); });
  a.cost = a.torque_sq_integral / std::abs(a.step_length);
  // Impact: impulse and lift-off scale with θ̇⁻ (sign dir on the orbit).
  const double thdot_minus = a.sigma_minus_star / sigma_minus_unit;
  const model::Vec2 impulse = imp.impulse * thdot_minus;
  a.impact_friction_ratio = impulse.y() > 0.0 ? std::abs(impulse.x()) / impulse.y() : kInf;
  a.liftoff_velocity = (next.swingFootJacobian(imp.q_plus) * imp.dq_plus).y() * thdot_minus;
  return a;
}

std::vector<std::string> hzdFailures(const HzdAnalysis& a, double mu) {
  std::vector<std::string> f;
  auto check = [&](bool ok, std::string msg) {
    if (!ok) f.push_back(std::move(msg));
  };
  check(a.stable, fmt::format("unstable: delta_sq_zero = {:.6g} is not in (0, 1)", a.delta_sq_zero));
  check(a.exists, fmt::format("no periodic orbit: zeta2-* = {:.6g} (V_zero(theta-) = {:.6g}), zeta2+* - V_max = "
                              "{:.6g} must be > 0",
                              a.zeta2_minus_star, a.v_zero_minus, a.stability_margin));
  check(a.star_in_domain, fmt::format("zeta2-* = {:.6g} is outside the domain ({:.6g}, {:.6g})",
                                      a.zeta2_minus_star, a.domain_lo, a.domain_hi));
  check(a.min_inertia > 0.0,
        fmt::format("the phase does not advance: min I(theta) = {:.6g} kg m^2 is not > 0", a.min_inertia));
  check(a.max_friction_ratio < mu,
        fmt::format("slip: max |Ft|/Fn = {} is not < mu = {}", ratioText(a.max_friction_ratio, "{:.6g}"), mu));
  check(a.min_normal_force > 0.0, fmt::format("lift-off: min Fn = {:.6g} N is not > 0", a.min_normal_force));
  check(a.impact_friction_ratio < mu, fmt::format("foot slips at impact: |impulse_t|/impulse_n = {} is not "
                                                  "< mu = {}",
                                                  ratioText(a.impact_friction_ratio, "{:.6g}"), mu));
  check(a.liftoff_velocity > 0.0, fmt::format("old stance foot does not lift off: vertical velocity {:.6g} m/s",
                                              a.liftoff_velocity));
  check(a.min_interior_clearance > 0.0,
        fmt::format("swing foot touches the ground inside the step: min height {:.6g} m",
                    a.min_interior_clearance));
  check(a.min_knee_flexion > 0.0 && a.max_knee_flexion < std::numbers::pi,
        fmt::format("knee flexion range [{:.6g}, {:.6g}] rad is not inside (0, pi)", a.min_knee_flexion,
                    a.max_knee_flexion));
  check(a.invariance_residual < 1e-6,
        fmt::format("not hybrid invariant: residual {:.3g} (s, y, ydot after impact)", a.invariance_residual));
  return f;
}

}  // namespace fivelink::gait
