#include "controllers/walking/gait_prediction.h"

#include <cmath>
#include <utility>

namespace fivelink::controllers {
namespace {

std::optional<double> finiteOrNone(double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; }

/// The orbit's values in the order of GaitPrediction's fields, NaN = not predicted.
struct Orbit {
  double step_time, step_length, zeta0_star, rate, min_normal_force, max_friction_ratio, peak_torque, clearance;
};

GaitPrediction fromOrbit(std::string analysis, const Orbit& o, std::vector<std::string> failures) {
  GaitPrediction p;
  p.analysis = std::move(analysis);
  p.step_time = finiteOrNone(o.step_time);
  p.step_length = finiteOrNone(o.step_length);
  p.zeta0_star = finiteOrNone(o.zeta0_star);
  p.rate = finiteOrNone(o.rate);
  p.min_normal_force = finiteOrNone(o.min_normal_force);
  p.max_friction_ratio = finiteOrNone(o.max_friction_ratio);
  p.peak_torque = finiteOrNone(o.peak_torque);
  p.swing_clearance = finiteOrNone(o.clearance);
  p.failures = std::move(failures);
  return p;
}

}  // namespace

GaitPrediction timeScalePrediction(const gait::GaitAnalysis& a, double mu) {
  const double length = a.samples.empty() ? std::nan("") : a.samples.back().geo.swing_foot.x();
  // The map on ζ0: ζ0'² = Δζ²(ζ0² − φ2(1)) (eq. 18), slope Δζ² at ζ0*.
  return fromOrbit("seed 002 time-scale gait analysis on the plant's model (gait analyze)",
                   {a.step_time, length, a.zeta0_star, a.delta_zeta_sq, a.min_normal_force, a.max_friction_ratio,
                    a.max_abs_torque, a.peak_clearance},
                   gait::gaitFailures(a, mu));
}

std::string gaitFailureText(const std::vector<std::string>& failures) {
  std::string out;
  for (const std::string& f : failures) out += (out.empty() ? "" : "; ") + f;
  return out;
}

GaitPrediction hzdPrediction(const gait::HzdAnalysis& a, double mu) {
  // σ⁺'² = δ²_zero(σ⁺² − 2V_zero(θ⁻)): slope δ²_zero at σ⁺* (docs/hzd.md).
  return fromOrbit("HZD restricted Poincaré map on the plant's model (gait analyze)",
                   {a.step_time, a.step_length, a.sigma_plus_star, a.delta_sq_zero, a.min_normal_force,
                    a.max_friction_ratio, a.max_abs_torque, a.peak_clearance},
                   gait::hzdFailures(a, mu));
}

}  // namespace fivelink::controllers
