#pragma once
/// The evaluation fact a walking controller's builder adds for the harness's
/// audit (controllers/evaluation_facts.h; harness/metrics/gait_audit.h): what
/// the gait's analysis on the plant's (true) model predicts for the walk, to
/// be set beside what the engine measures. A quantity the analysis does not
/// predict for this controller is left empty, and the audit says so.
/// `failures` are the analysis's failed conditions (gait::gaitFailures,
/// gait::hzdFailures: not invariant, out of its domain, negative normal
/// force, ...): `fivelink run` warns on them and `--strict` refuses the run.
#include <optional>
#include <string>
#include <vector>

#include "gait/timescale/gait_analysis.h"
#include "gait/hzd/hzd_zero_dynamics.h"

namespace fivelink::controllers {

struct GaitPrediction {
  std::string analysis;  ///< which analysis predicted it, e.g. "seed 002 time-scale gait (Poincaré map eq. 18)"
  std::optional<double> step_time;         ///< s, one step on the orbit
  std::optional<double> step_length;       ///< m, swing-foot x at the end of the step
  std::optional<double> zeta0_star;        ///< kg·m²/s, ζ just after an impact on the orbit
  std::optional<double> rate;              ///< the return map's slope at its fixed point (Δζ², δ²_zero)
  std::optional<double> min_normal_force;  ///< N, stance foot on the orbit
  std::optional<double> max_friction_ratio;  ///< |F_t|/F_n, stance foot on the orbit
  std::optional<double> peak_torque;       ///< N·m, largest |u_j| over the step
  std::optional<double> swing_clearance;   ///< m, the swing foot's peak height above the stance foot
  std::vector<std::string> failures;       ///< failed conditions of the analysis (empty: it passes)
};

/// From the analysis of a time-scale gait (law (40)): the orbit's quantities,
/// rate Δζ² (the slope of eq. 18 on ζ0 at ζ0*) and gaitFailures(a, mu).
GaitPrediction timeScalePrediction(const gait::GaitAnalysis& a, double mu);
/// The failures as one line: "FAILURE; FAILURE; ...".
std::string gaitFailureText(const std::vector<std::string>& failures);
/// From the restricted Poincaré map of an HZD gait: rate δ²_zero, hzdFailures(a, mu).
GaitPrediction hzdPrediction(const gait::HzdAnalysis& a, double mu);

}  // namespace fivelink::controllers
