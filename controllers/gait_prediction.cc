#include "controllers/gait_prediction.h"

#include <cmath>

namespace fivelink::controllers {
namespace {

std::optional<double> finite(double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; }

}  // namespace

GaitPrediction timeScalePrediction(const gait::GaitAnalysis& a, double mu) {
  GaitPrediction p;
  p.analysis = "seed 002 time-scale gait analysis on the plant's model (gait analyze)";
  p.step_time = finite(a.step_time);
  if (!a.samples.empty()) p.step_length = finite(a.samples.back().geo.swing_foot.x());
  p.zeta0_star = finite(a.zeta0_star);
  // The map on ζ0: ζ0'² = Δζ²(ζ0² − φ2(1)) (eq. 18), slope Δζ² at ζ0*.
  p.rate = finite(a.delta_zeta_sq);
  p.min_normal_force = finite(a.min_normal_force);
  p.max_friction_ratio = finite(a.max_friction_ratio);
  p.peak_torque = finite(a.max_abs_torque);
  p.swing_clearance = finite(a.peak_clearance);
  p.failures = gait::gaitFailures(a, mu);
  return p;
}

std::string gaitFailureText(const std::vector<std::string>& failures) {
  std::string out;
  for (const std::string& f : failures) out += (out.empty() ? "" : "; ") + f;
  return out;
}

GaitPrediction hzdPrediction(const gait::HzdAnalysis& a, double mu) {
  GaitPrediction p;
  p.analysis = "HZD restricted Poincaré map on the plant's model (gait analyze)";
  p.step_time = finite(a.step_time);
  p.step_length = finite(a.step_length);
  p.zeta0_star = finite(a.sigma_plus_star);
  // σ⁺'² = δ²_zero(σ⁺² − 2V_zero(θ⁻)): slope δ²_zero at σ⁺* (docs/hzd.md).
  p.rate = finite(a.delta_sq_zero);
  p.min_normal_force = finite(a.min_normal_force);
  p.max_friction_ratio = finite(a.max_friction_ratio);
  p.peak_torque = finite(a.max_abs_torque);
  p.swing_clearance = finite(a.peak_clearance);
  p.failures = gait::hzdFailures(a, mu);
  return p;
}

}  // namespace fivelink::controllers
