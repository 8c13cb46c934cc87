#include "gait/timescale/gait_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "gait/report_value.h"

namespace fivelink::gait {
namespace {

/// JSON has no NaN/inf: write them as null.
nlohmann::json num(double x) { return reportNumber(x); }

}  // namespace

nlohmann::json convergenceJson(const GaitAnalysis& a, double factor, double rel_tol) {
  nlohmann::json j;
  j["eta0_over_eta_star"] = factor;
  if (!std::isfinite(a.eta_star)) {
    j["steps"] = nullptr;
    j["converged"] = false;
    return j;
  }
  const Convergence c = iterateMap(a.map, factor * a.eta_star, rel_tol);
  j["steps"] = c.converged ? nlohmann::json(c.steps) : nlohmann::json();
  j["converged"] = c.converged;
  j["left_domain"] = c.left_domain;
  nlohmann::json z = nlohmann::json::array();
  for (double v : c.zeta0) z.push_back(v);
  j["zeta0"] = z;
  return j;
}

nlohmann::json analysisJson(const GaitAnalysis& a, double mu, double rel_tol) {
  nlohmann::json j;
  j["delta_zeta"] = num(a.delta_zeta);
  j["delta_zeta_sq"] = num(a.delta_zeta_sq);
  j["stable"] = a.stable;
  j["eta_star"] = num(a.eta_star);
  j["zeta0_star"] = num(a.zeta0_star);
  j["zeta0_star_seed_sign"] = num(-a.zeta0_star);
  j["zeta1_star"] = num(a.zeta1_star);
  j["zeta_sign_note"] =
      "zeta0_star: angular momentum about the stance foot just after impact, our sign "
      "(forward rotation positive, model::ChainModel::zeta); the seed's zeta = B_perp M qdot "
      "has the opposite sign, so compare zeta0_star_seed_sign with its -8.01";
  j["phi2_1"] = num(a.phi2_1);
  j["phi2_1_error_estimate"] = num(a.phi2_1_error);
  j["phi2_max"] = num(a.phi2_max);
  j["s_phi2_max"] = num(a.s_phi2_max);
  j["eta_star_in_domain"] = a.eta_star_in_domain;
  j["domain_margin"] = num(a.domain_margin);
  j["domain_eta"] = {num(a.domain_lo), num(a.domain_hi)};
  j["mu"] = mu;
  putRatio(j, "max_friction_ratio", a.max_friction_ratio);
  j["min_normal_force"] = num(a.min_normal_force);
  j["max_normal_force"] = num(a.max_normal_force);
  j["forward_margin"] = num(a.forward_margin);
  j["min_interior_clearance"] = num(a.min_interior_clearance);
  j["peak_clearance"] = num(a.peak_clearance);
  j["s_peak_clearance"] = num(a.s_peak_clearance);
  j["min_knee_flexion"] = num(a.min_knee_flexion);
  j["max_knee_flexion"] = num(a.max_knee_flexion);
  j["work"] = num(a.work);
  j["actuator_work"] = num(a.actuator_work);
  j["max_abs_torque"] = num(a.max_abs_torque);
  j["impact_impulse"] = {num(a.impact_impulse.x()), num(a.impact_impulse.y())};
  putRatio(j, "impact_friction_ratio", a.impact_friction_ratio);
  j["liftoff_velocity"] = num(a.liftoff_velocity);
  j["sdot0"] = num(a.sdot0);
  j["sdot1"] = num(a.sdot1);
  j["step_time"] = num(a.step_time);
  j["relabel_residual"] = num(a.relabel_residual);
  j["impact_velocity_residual"] = num(a.impact_velocity_residual);
  j["steps_to_converge"] = {{"rel_tol", rel_tol},
                            {"from_0.5_eta_star", convergenceJson(a, 0.5, rel_tol)},
                            {"from_1.5_eta_star", convergenceJson(a, 1.5, rel_tol)}};
  nlohmann::json fails = nlohmann::json::array();
  for (const auto& f : gaitFailures(a, mu)) fails.push_back(f);
  j["failures"] = fails;
  j["ok"] = fails.empty();
  return j;
}

void writeGaitCsv(const std::string& dir, const GaitAnalysis& a) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/gait_samples.csv";
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("gait plots: cannot write {}", path));
  out << "s,q1,q2,q3,q4,q5,dq1,dq2,dq3,dq4,dq5,phi2,zeta,sdot,sddot,Ft,Fn,u1,u2,u3,u4,"
         "swing_x,swing_y\n";
  for (const GaitSample& smp : a.samples) {
    out << fmt::format("{:.6f}", smp.geo.s);
    for (int i = 0; i < 5; ++i) out << fmt::format(",{:.9g}", smp.geo.traj.q(i));
    for (int i = 0; i < 5; ++i) out << fmt::format(",{:.9g}", smp.geo.traj.dq(i));
    out << fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", smp.phi2, smp.zeta,
                       std::sqrt(std::max(0.0, smp.dyn.sdot_sq)), smp.dyn.sddot,
                       smp.dyn.force.x(), smp.dyn.force.y());
    for (int i = 0; i < 4; ++i) out << fmt::format(",{:.9g}", smp.dyn.u(i));
    out << fmt::format(",{:.9g},{:.9g}\n", smp.geo.swing_foot.x(), smp.geo.swing_foot.y());
  }
  const std::string rpath = dir + "/return_map.csv";
  std::ofstream rm(rpath);
  if (!rm) throw std::runtime_error(fmt::format("gait plots: cannot write {}", rpath));
  rm << "eta_k,eta_k1,eta_star,domain_lo,domain_hi\n";
  const double e = std::isfinite(a.eta_star) ? a.eta_star : 1.0;
  for (int k = 0; k <= 100; ++k) {
    const double eta = e * (0.02 * k);
    rm << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", eta, a.map.apply(eta), a.eta_star,
                      a.domain_lo, a.domain_hi);
  }
}

}  // namespace fivelink::gait
