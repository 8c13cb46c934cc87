#include "gait/hzd/hzd_design.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "gait/gait_robot.h"
#include "gait/hzd/hzd_fit.h"
#include "gait/hzd/hzd_invariance.h"
#include "gait/hzd/hzd_report.h"
#include "gait/optim/slsqp_solve.h"

namespace fivelink::gait {
namespace {

using VecX = Eigen::VectorXd;

struct Problem {
  const model::FiveLinkModel* model = nullptr;
  model::Leg stance = model::Leg::kLeft;
  HzdDesignOptions opt;
  HzdGait start;
  int n = 0;
  double mg = 0.0;
  double cost_ref = 1.0, v_ref = 1.0, inertia_ref = 1.0, zeta2_ref = 1.0;
  double step = 0.0;  ///< the step-length target (0 when the speed is constrained instead)
};

HzdGait gaitOf(const Problem& p, const VecX& x) {
  HzdGait g = p.start;
  BezierCoeffs a = g.alpha();
  const int m = g.degree();
  for (int k = 2; k <= m; ++k) a.col(k) = x.segment<4>(1 + 4 * (k - 2));
  g = HzdGait(g.c0(), g.c(), g.thetaPlus(), x(0), g.h0(), g.H0(), a);
  return closeHybridInvariance(*p.model, g, p.stance);
}

VecX decisionOf(const HzdGait& g) {
  VecX x(1 + 4 * (g.degree() - 1));
  x(0) = g.thetaMinus();
  for (int k = 2; k <= g.degree(); ++k) x.segment<4>(1 + 4 * (k - 2)) = g.alpha().col(k);
  return x;
}

using Evaluation = SlsqpValues;  ///< objective, inequalities (≤ 0), equalities (= 0)

HzdAnalysis analysisOf(const Problem& p, const HzdGait& g, int panels) {
  HzdAnalysisOptions ao;
  ao.panels = panels;
  ao.mu = p.opt.mu;
  HzdAnalysis a = analyzeHzdGait(*p.model, g, p.stance, ao);
  if (!(std::isfinite(a.zeta2_minus_star) && a.zeta2_minus_star > 0.0)) {
    ao.zeta2_minus = p.zeta2_ref;  // no fixed point here: the orbit terms at the start's ζ2⁻*
    a = analyzeHzdGait(*p.model, g, p.stance, ao);
  }
  return a;
}

Evaluation evaluate(const Problem& p, const VecX& x) {
  Evaluation e;
  HzdGait g;
  try {
    g = gaitOf(p, x);
  } catch (const std::invalid_argument&) {  // the phase does not move: far from feasible
    e.n_ineq = 13 + (p.opt.panels - 1) + (std::isfinite(p.opt.torque_limit) ? 1 : 0);
    e.n_eq = 2;
    e.values.assign(1 + e.n_ineq + e.n_eq, 1e3);
    return e;
  }
  const HzdAnalysis a = analysisOf(p, g, p.opt.panels);
  const HzdDesignOptions& o = p.opt;
  auto& v = e.values;
  v.push_back(a.cost / p.cost_ref);
  // Inequalities, each scaled to O(1).
  v.push_back(a.delta_sq_zero - o.max_delta_sq);
  v.push_back(0.01 - a.delta_sq_zero);
  const double d2 = a.delta_sq_zero;
  v.push_back((d2 * a.v_zero_minus + (1.0 - d2) * a.v_max + o.fixed_point_margin * d2 * std::abs(a.v_zero_minus)) /
              p.v_ref);
  // From σ⁺ = lo·σ⁺*: lo²·ζ2⁺* ≥ (1 + margin)V_max, times (1 − δ²) > 0.
  const double lo2 = o.domain_lo_factor * o.domain_lo_factor, hi2 = o.domain_hi_factor * o.domain_hi_factor;
  v.push_back(((1.0 + o.fixed_point_margin) * (1.0 - d2) * a.v_max + lo2 * d2 * a.v_zero_minus) / p.v_ref);
  // The friction and lift-off interval (a.domain_lo also holds V_max/δ², bounded above).
  const double z = a.zeta2_minus_star > 0.0 ? a.zeta2_minus_star : p.zeta2_ref;
  v.push_back(std::clamp(a.friction_lo / z, -10.0, 10.0) - lo2);
  v.push_back(hi2 - std::clamp(a.domain_hi / z, -10.0, 10.0));
  v.push_back(a.max_friction_ratio - (o.mu - o.mu_margin));
  v.push_back(a.impact_friction_ratio - (o.mu - o.mu_margin));
  v.push_back((o.min_normal_force_frac * p.mg - a.min_normal_force) / p.mg);
  v.push_back(0.01 - a.liftoff_velocity);
  v.push_back(0.5 - a.min_inertia / p.inertia_ref);
  v.push_back(o.min_knee - a.min_knee_flexion);
  v.push_back(a.max_knee_flexion - (std::numbers::pi - o.min_knee));
  const int n = static_cast<int>(a.samples.size()) - 1;
  for (int k = 1; k < n; ++k) {
    const double s = static_cast<double>(k) / n;
    v.push_back((o.clearance * 4.0 * s * (1.0 - s) - a.samples[k].swing_foot.y()) / 0.01);
  }
  if (std::isfinite(o.torque_limit)) v.push_back(a.max_abs_torque / o.torque_limit - 1.0);
  e.n_ineq = static_cast<int>(v.size()) - 1;
  // Equalities: the swing foot on the ground at θ⁻, and the step or the speed.
  const model::Vec2 foot = p.model->chain(p.stance).swingFoot(g.manifold(g.thetaMinus()).q);
  v.push_back(foot.y() / 0.01);
  if (p.step > 0.0) v.push_back((foot.x() - p.step) / 0.01);
  else v.push_back((a.step_length / a.step_time - o.speed) / 0.01);
  e.n_eq = static_cast<int>(v.size()) - 1 - e.n_ineq;
  for (double& y : v)
    if (!std::isfinite(y)) y = 1e3;  // an undefined orbit: far from feasible
  return e;
}

}  // namespace

void HzdDesignOptions::validate() const {
  auto bad = [](const char* key, double v, const char* range) {
    throw std::invalid_argument(fmt::format("gait optimize --method hzd: {} = {} is outside {}", key, v, range));
  };
  if (!(degree >= 4 && degree <= 12)) bad("--degree", degree, "[4, 12]");
  if (!(step >= 0.0 && step <= 1.0)) bad("--step", step, "(0, 1] m");
  if (!(speed >= 0.0 && speed <= 5.0)) bad("--speed", speed, "(0, 5] m/s");
  if (step > 0.0 && speed > 0.0) throw std::invalid_argument("gait optimize --method hzd: give --step or --speed, not both");
  if (!(mu > 0.0 && mu <= 10.0)) bad("--mu", mu, "(0, 10]");
  if (!(mu_margin >= 0.0 && mu_margin < mu)) bad("--mu-margin", mu_margin, "[0, mu)");
  if (!(min_normal_force_frac >= 0.0 && min_normal_force_frac < 1.0))
    bad("--min-normal-force", min_normal_force_frac, "[0, 1)");
  if (!(max_delta_sq > 0.0 && max_delta_sq < 1.0)) bad("--max-delta-sq", max_delta_sq, "(0, 1)");
  if (!(domain_lo_factor > 0.0 && domain_lo_factor <= 1.0)) bad("domain_lo_factor", domain_lo_factor, "(0, 1]");
  if (!(domain_hi_factor >= 1.0 && domain_hi_factor <= 3.0)) bad("domain_hi_factor", domain_hi_factor, "[1, 3]");
  if (!(fixed_point_margin >= 0.0 && fixed_point_margin <= 10.0))
    bad("fixed_point_margin", fixed_point_margin, "[0, 10]");
  if (!(clearance >= 0.0 && clearance <= 0.5)) bad("--clearance", clearance, "[0, 0.5] m");
  if (!(min_knee >= 0.0 && min_knee < 1.5)) bad("min_knee", min_knee, "[0, 1.5)");
  if (!(torque_limit > 0.0)) bad("torque_limit", torque_limit, "(0, inf] N m");
  if (!(panels >= 8 && panels <= 2000 && panels % 2 == 0)) bad("panels", panels, "[8, 2000], even");
  if (!(max_evals >= 1 && max_evals <= 1000000)) bad("--max-evals", max_evals, "[1, 1e6]");
}

HzdDesign designHzdGait(const model::RobotDescription& robot, const GaitFile& start, const std::string& start_path,
                        const HzdDesignOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const model::FiveLinkModel model(robot.params);
  Problem p;
  p.model = &model;
  p.stance = start.stance;
  p.opt = options;
  p.start = fitHzdToTimeScale(model, start.trajectory, start.stance, options.degree);
  p.n = 1 + 4 * (options.degree - 1);
  const model::ChainModel& chain = model.chain(p.stance);
  p.mg = chain.totalMass() * chain.params().gravity;
  const HzdAnalysis a0 = analyzeHzdGait(model, p.start, p.stance, {options.panels, options.mu});
  if (!(a0.exists && std::isfinite(a0.cost) && a0.min_inertia > 0.0))
    throw std::invalid_argument(fmt::format(
        "gait optimize --method hzd: the HZD gait fitted to {} has no periodic orbit (delta_sq_zero = {:.4g}, "
        "zeta2-* = {:.4g}); start from another time-scale gait",
        start_path, a0.delta_sq_zero, a0.zeta2_minus_star));
  p.cost_ref = a0.cost;
  p.v_ref = std::abs(a0.v_zero_minus);
  p.inertia_ref = a0.min_inertia;
  p.zeta2_ref = a0.zeta2_minus_star;
  p.step = options.speed > 0.0 ? 0.0 : (options.step > 0.0 ? options.step : a0.step_length);

  const VecX x0 = decisionOf(p.start);
  SlsqpSettings settings;
  settings.lower.resize(p.n);
  settings.upper.resize(p.n);
  for (int i = 0; i < p.n; ++i) {
    const double w = i == 0 ? 0.3 : 1.0;  // θ⁻ within 0.3 rad, each α within 1 rad of the start
    settings.lower[i] = x0(i) - w;
    settings.upper[i] = x0(i) + w;
  }
  settings.xtol_rel = 1e-8;
  settings.max_evals = options.max_evals;
  settings.who = "gait optimize --method hzd";
  const SlsqpOutcome r = solveSlsqp([&p](const VecX& x) { return evaluate(p, x); }, x0, settings);
  const VecX& xf = r.x;
  const Evaluation ef = evaluate(p, xf);
  HzdDesign d;
  d.status = r.status;
  d.evaluations = r.evaluations;
  d.max_violation = maxViolation(ef);
  HzdGaitFile& f = d.file;
  f.robot = gaitRobotOf(robot);
  f.stance = p.stance;
  f.mu = options.mu;
  f.gait = gaitOf(p, xf);
  d.analysis = analyzeHzdGait(model, f.gait, p.stance, {200, options.mu});
  f.step_length = d.analysis.step_length;
  d.start_cost = a0.cost;
  d.cost = d.analysis.cost;
  f.record["predicted"] = hzdAnalysisJson(d.analysis, options.mu);
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.record["solver"] = {{"algorithm", "NLopt LD_SLSQP, forward-difference gradients"},
                        {"status", d.status},
                        {"evaluations", d.evaluations},
                        {"max_violation", d.max_violation},
                        {"start", start_path},
                        {"start_cost", d.start_cost},
                        {"degree", options.degree},
                        {"step", p.step},
                        {"speed", options.speed},
                        {"mu_margin", options.mu_margin},
                        {"min_normal_force_frac", options.min_normal_force_frac},
                        {"max_delta_sq", options.max_delta_sq},
                        {"fixed_point_margin", options.fixed_point_margin},
                        {"domain_factors", {options.domain_lo_factor, options.domain_hi_factor}},
                        {"clearance", options.clearance},
                        {"torque_limit", std::isfinite(options.torque_limit) ? nlohmann::json(options.torque_limit)
                                                                              : nlohmann::json("inf")},
                        {"panels", options.panels}};
  return d;
}

}  // namespace fivelink::gait
