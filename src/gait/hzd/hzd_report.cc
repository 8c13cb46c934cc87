#include "gait/hzd/hzd_report.h"

#include <cmath>

#include <fmt/format.h>

#include "gait/report_value.h"

namespace fivelink::gait {
namespace {

nlohmann::json num(double x) { return reportNumber(x); }

double get(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : std::nan("");
}

}  // namespace

nlohmann::json hzdConvergenceJson(const HzdAnalysis& a, double factor, double rel_tol) {
  nlohmann::json j;
  j["sigma_plus_over_star"] = factor;
  if (!a.exists) {
    j["steps"] = nullptr;
    j["converged"] = false;
    return j;
  }
  // In gait/poincare.h's variables: η = 2ζ2⁻, and σ⁺ = √(δ² η) there.
  const double eta0 = factor * factor * 2.0 * a.zeta2_minus_star;
  const Convergence c = iterateMap(a.map, eta0, rel_tol);
  j["steps"] = c.converged ? nlohmann::json(c.steps) : nlohmann::json();
  j["converged"] = c.converged;
  j["left_domain"] = c.left_domain;
  j["sigma_plus"] = c.zeta0;
  return j;
}

nlohmann::json hzdAnalysisJson(const HzdAnalysis& a, double mu, double rel_tol) {
  nlohmann::json j;
  j["method"] = "hzd";
  j["delta_zero"] = num(a.delta_zero);
  j["delta_sq_zero"] = num(a.delta_sq_zero);
  j["stable"] = a.stable;
  j["v_zero_minus"] = num(a.v_zero_minus);
  j["v_zero_minus_error_estimate"] = num(a.v_zero_minus_error);
  j["v_max"] = num(a.v_max);
  j["theta_v_max"] = num(a.theta_v_max);
  j["zeta2_minus_star"] = num(a.zeta2_minus_star);
  j["zeta2_plus_star"] = num(a.zeta2_plus_star);
  j["sigma_plus_star"] = num(a.sigma_plus_star);
  j["sigma_minus_star"] = num(a.sigma_minus_star);
  j["fixed_point_exists"] = a.exists;
  j["stability_margin"] = num(a.stability_margin);
  j["domain_zeta2_minus"] = {num(a.domain_lo), num(a.domain_hi)};
  j["fixed_point_in_domain"] = a.star_in_domain;
  j["sign_note"] =
      "sigma: angular momentum about the stance foot, forward rotation positive (model::ChainModel::zeta); "
      "zeta2 = sigma^2 / 2; the map acts on zeta2 just before impact";
  j["min_inertia"] = num(a.min_inertia);
  j["theta_dot_plus"] = num(a.theta_dot_plus);
  j["theta_dot_minus"] = num(a.theta_dot_minus);
  j["step_time"] = num(a.step_time);
  j["step_length"] = num(a.step_length);
  j["speed"] = num(a.step_length / a.step_time);
  j["torque_sq_integral"] = num(a.torque_sq_integral);
  j["cost"] = num(a.cost);
  j["max_abs_torque"] = num(a.max_abs_torque);
  j["mu"] = mu;
  j["min_normal_force"] = num(a.min_normal_force);
  j["max_normal_force"] = num(a.max_normal_force);
  putRatio(j, "max_friction_ratio", a.max_friction_ratio);
  putRatio(j, "impact_friction_ratio", a.impact_friction_ratio);
  j["liftoff_velocity"] = num(a.liftoff_velocity);
  j["min_interior_clearance"] = num(a.min_interior_clearance);
  j["peak_clearance"] = num(a.peak_clearance);
  j["min_knee_flexion"] = num(a.min_knee_flexion);
  j["max_knee_flexion"] = num(a.max_knee_flexion);
  j["invariance_residual"] = num(a.invariance_residual);
  j["steps_to_converge"] = {{"rel_tol", rel_tol},
                            {"from_0.8_sigma_plus_star", hzdConvergenceJson(a, 0.8, rel_tol)},
                            {"from_1.2_sigma_plus_star", hzdConvergenceJson(a, 1.2, rel_tol)}};
  nlohmann::json fails = nlohmann::json::array();
  for (const auto& f : hzdFailures(a, mu)) fails.push_back(f);
  j["failures"] = fails;
  j["ok"] = fails.empty();
  return j;
}

std::string hzdAnalysisText(const nlohmann::json& j) {
  const auto& sc = j["steps_to_converge"];
  const auto& dom = j["domain_zeta2_minus"];
  auto d = [&](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
  return fmt::format(
      "  delta^2_zero       {:.6f}  (stable: {})\n"
      "  V_zero(theta-)     {:.6f}  (error estimate {:.2e})\n"
      "  V_max              {:.6f}  at theta = {:.4f} rad\n"
      "  zeta2-*            {:.6f}  domain ({:.4f}, {:.4f}), in domain: {}\n"
      "  zeta2+*            {:.6f}  (zeta2+* - V_max = {:.6f}; fixed point exists: {})\n"
      "  sigma+*            {:.6f}  sigma-* {:.6f} kg m^2/s\n"
      "  step               {:.4f} m in {:.4f} s ({:.4f} m/s)\n"
      "  int |u|^2 dt       {:.3f} N^2 m^2 s   per metre {:.3f}   max |u| {:.3f} N m\n"
      "  Fn range           [{:.2f}, {:.2f}] N\n"
      "  max |Ft|/Fn        {}  impact |Lt|/Ln {}  (mu {})\n"
      "  swing clearance    min interior {:.4f} m, peak {:.4f} m\n"
      "  invariance         residual {:.2e}\n"
      "  steps to converge  {} from 0.8 sigma+*, {} from 1.2 sigma+* (tol {})\n",
      get(j, "delta_sq_zero"), j["stable"].get<bool>(), get(j, "v_zero_minus"), get(j, "v_zero_minus_error_estimate"),
      get(j, "v_max"), get(j, "theta_v_max"), get(j, "zeta2_minus_star"), d(dom[0]), d(dom[1]),
      j["fixed_point_in_domain"].get<bool>(), get(j, "zeta2_plus_star"), get(j, "stability_margin"),
      j["fixed_point_exists"].get<bool>(), get(j, "sigma_plus_star"), get(j, "sigma_minus_star"),
      get(j, "step_length"), get(j, "step_time"), get(j, "speed"), get(j, "torque_sq_integral"), get(j, "cost"),
      get(j, "max_abs_torque"), get(j, "min_normal_force"), get(j, "max_normal_force"), ratioText(j, "max_friction_ratio", "{:.4f}"),
      ratioText(j, "impact_friction_ratio", "{:.4f}"), get(j, "mu"), get(j, "min_interior_clearance"), get(j, "peak_clearance"),
      get(j, "invariance_residual"), sc["from_0.8_sigma_plus_star"]["steps"].dump(),
      sc["from_1.2_sigma_plus_star"]["steps"].dump(), sc["rel_tol"].get<double>());
}

}  // namespace fivelink::gait
