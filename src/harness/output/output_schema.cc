#include "harness/output/output_schema.h"

#include <algorithm>
#include <set>

#include "harness/config/disturbance_kind.h"
#include "harness/metrics/observer_registry.h"

namespace fivelink::harness {
namespace {

/// The keys the harness writes itself, without the registered observers'.
const std::vector<SummaryKey>& harnessKeys() {
  static const std::vector<SummaryKey> keys = {
      {"scenario", "", "scenario name"},
      {"status", "", "completed | fell | diverged | error"},
      {"fall_category", "", "hip_low | torso_tilt | non_foot_contact | stance_lift_off; null unless status = fell"},
      {"fall_detail", "", "the stop rule that fired, with the time and the measured values"},
      {"error", "", "why a diverged or failed run stopped"},
      {"plant_model_differences", "",
       "only with plant.mjcf: where the MJCF's inertial data and geometry differ from plant.robot, "
       "\"link quantity: robot -> mjcf\" (fivelink check-model); the harness evaluates with the MJCF's"},
      {"duration_s", "s", "simulated time"},
      {"steps", "", "touchdowns detected (walking); 0 otherwise"},
      {"engine_steps", "", "mj_step calls"},
      {"wall_time_s", "s", "wall time of the whole run: the sum of wall_time_per_phase_s"},
      {"wall_time_per_phase_s", "s", "stepping (setup and loop), replay, outputs, plots, renders"},
      {"real_time_factor_stepping", "", "duration_s / wall_time_per_phase_s.stepping"},
      {"mu", "", "the ground's friction coefficient (the LuGre beta on Hunt-Crossley ground)"},
      {"renders", "", "frames written and the stick diagram's path (--render)"},
      {"disturbances", "",
       "the scenario's [[disturbance]] entries, in file order (absent without any): kind, name, keys and "
       "applied (what the entry did, as its kind measures it; {} for a kind that reports nothing)"},
      {"plots_error", "", "set when scripts/plots.py failed"},
      {"metrics.controller", "", "controller name"},
      {"metrics.max_abs_torque", "N·m", "largest |ctrl| per actuator"},
      {"metrics.chattering", "N·m/s", "total variation of the joint torques per second"},
      {"metrics.min_normal_force", "N",
       "per foot: smallest normal force where the foot should be on the ground (the stance foot in single "
       "support; both feet in double support), after record.settle_time"},
      {"metrics.min_normal_force_steady", "N", "as min_normal_force, skipping 5 ms after every contact event"},
      {"metrics.mu", "", "as the top-level mu"},
      {"metrics.max_friction_ratio", "", "largest |F_t|/F_n of a loaded foot (> 5 % of the weight)"},
      {"metrics.max_friction_ratio_steady", "", "as max_friction_ratio, skipping 5 ms after every contact event"},
      {"metrics.max_friction_ratio_single_support", "", "walking: largest |F_t|/F_n of the stance foot in single support"},
      {"metrics.foot_slip_mm", "mm", "per foot: largest slip of the loaded contact point (rolling excluded)"},
      {"metrics.foot_lift_mm", "mm", "double support, per foot: largest rise of the foot tip above its start"},
      {"metrics.max_penetration_mm", "mm", "per foot: deepest penetration while loaded"},
      {"metrics.mean_loaded_penetration_mm", "mm", "per foot: mean penetration while loaded"},
      {"metrics.min_hip_height", "m", "lowest hip height above the lower foot"},
      {"metrics.max_torso_deviation_rad", "rad", "largest |theta3|"},
      {"metrics.max_abs_joint_error_rad", "rad", "largest |theta_d - theta| over the links"},
      {"metrics.rms_joint_error_rad", "rad", "RMS of theta_d - theta (mean over the five links)"},
      {"metrics.max_abs_error", "m or rad", "task space, per coordinate (x_h, y_h in m; theta3 in rad): largest |e|"},
      {"metrics.rms_error", "m or rad", "task space, per coordinate: RMS of e"},
      {"metrics.per_step[].t_touchdown", "s", "walking, one record per step: time of the touchdown that ends it"},
      {"metrics.per_step[].x_touchdown", "m", "world x of the foot that landed"},
      {"metrics.per_step[].duration", "s", "step duration"},
      {"metrics.per_step[].length", "m", "x of the landing foot minus x of the previous one"},
      {"metrics.per_step[].peak_swing_height", "m", "highest swing foot above the stance foot"},
      {"metrics.per_step[].max_friction_ratio", "", "stance foot, single support"},
      {"metrics.per_step[].max_friction_ratio_transfer", "", "either loaded foot while both touch the ground"},
      {"metrics.per_step[].min_normal_force", "N", "stance foot, single support; null without a sample"},
      {"metrics.per_step[].stance_slip_mm", "mm", "slip of the stance contact point in the step"},
      {"metrics.per_step[].peak_normal_force", "N", "either foot (the touchdown impact peak)"},
      {"metrics.per_step[].peak_torque", "N·m", "|tau| per joint role: stance_knee, stance_hip, swing_hip, swing_knee"},
      {"metrics.per_step[].actuator_work", "J", "sum over the joints of the integral of |tau omega| over the step"},
      {"metrics.per_step[].zeta0", "kg·m²/s", "zeta just after the touchdown that ends the step"},
      {"metrics.per_step[].rms_tracking_error_rad", "rad", "RMS joint tracking error over the step"},
      {"metrics.zeta0", "kg·m²/s",
       "angular momentum about the stance foot on the plant's model: [0] at the start, [k] just after touchdown k; "
       "forward rotation positive (seed 002 uses the opposite sign)"},
      {"metrics.zeta0_predicted", "kg·m²/s", "fixed point zeta0* of the gait's Poincaré map"},
      {"metrics.s_at_touchdown", "", "the controller's phase s at each touchdown"},
      {"metrics.rms_tracking_error_per_step", "rad", "as per_step[].rms_tracking_error_rad"},
      {"metrics.zeta0_converged", "kg·m²/s",
       "the measured fixed point, metrics.convergence.fixed_point; null when the return map has none"},
      {"metrics.zeta0_offset", "", "(zeta0_converged - zeta0_predicted) / zeta0_predicted"},
      {"metrics.actuator_work_per_step", "J", "mean of per_step[].actuator_work; null without a step"},
      {"metrics.cost_of_transport", "", "sum of per_step[].actuator_work / (m g sum of per_step[].length), m the plant's mass"},
      {"metrics.peak_torque", "N·m", "largest per_step[].peak_torque of any joint in any step"},
      {"metrics.steps_to_converge", "",
       "first zeta0 index after which zeta0 stays within the band (2 %) of the measured fixed point; null, with "
       "metrics.convergence.reason, when the run ends outside it or the return map has no fixed point"},
      {"metrics.zeta0_settled", "", "steps_to_converge is not null"},
      {"metrics.convergence.state", "",
       "the measured return map zeta0(k+1) = a + b zeta0(k), least squares over the tail (docs/metrics.md): "
       "converging (0 <= b < 1), oscillating (-1 < b < 0), constant, rate_not_measurable, "
       "oscillating_not_converging (b <= -1), diverging (b >= 1), too_few_touchdowns, not_completed"},
      {"metrics.convergence.band", "", "relative band of steps_to_converge"},
      {"metrics.convergence.first", "", "first zeta0 index of the settled tail: from 1 (or stair_touchdown + 1), after any pairs a disturbance left off the map"},
      {"metrics.convergence.pairs", "", "pairs (zeta0[k], zeta0[k+1]) in the fit"},
      {"metrics.convergence.fixed_point", "kg·m²/s", "a / (1 - b); the tail's mean when the rate is not measurable"},
      {"metrics.convergence.fixed_point_se", "kg·m²/s", "its standard error (delta method on the regression)"},
      {"metrics.convergence.rate", "", "b, the fitted slope of the return map"},
      {"metrics.convergence.rate_se", "", "standard error of b from the regression's residuals"},
      {"metrics.convergence.rate_predicted", "",
       "the gait's predicted slope at its fixed point: seed 002's Delta zeta^2, HZD's delta^2_zero; null without"},
      {"metrics.convergence.residual_rms", "kg·m²/s", "RMS residual of the fit"},
      {"metrics.convergence.remaining_drift", "", "|zeta0[n] - fixed_point| / |fixed_point| at the last touchdown"},
      {"metrics.convergence.steps_more", "", "drift outside the band: touchdowns the fitted rate still needs"},
      {"metrics.convergence.reason", "", "why steps_to_converge or the rate is null; null otherwise"},
      {"metrics.audit.predicted", "", "the controller's builder handed the gait's predictions (law40, pd_walk, hzd)"},
      {"metrics.audit.analysis", "", "which analysis predicted the values, or why there is none"},
      {"metrics.audit.analysis_failures", "", "the gait analysis's failed conditions on the plant's model (gait analyze)"},
      {"metrics.audit.outside", "", "the quantities outside their band (fivelink run prints one warning line)"},
      {"metrics.audit.quantities.step_time", "s",
       "{unit, predicted, measured, ratio, band, verdict} for each quantity; verdict ok | outside | "
       "no_prediction | not_measured; measured over the settled steps (from the zeta0 index steps_to_converge, "
       "never the first). Step time: their mean duration, band ratio in [0.9, 1.1]"},
      {"metrics.audit.quantities.step_length", "m", "mean over the settled steps, ratio in [0.9, 1.1]"},
      {"metrics.audit.quantities.zeta0_star", "kg·m²/s", "convergence.fixed_point, ratio in [0.95, 1.05]"},
      {"metrics.audit.quantities.rate", "",
       "convergence.rate (measured_se its standard error), |measured - predicted| <= 0.15 + 2 standard errors"},
      {"metrics.audit.quantities.min_normal_force", "N", "smallest per_step[].min_normal_force of the settled steps, ratio >= 0.5"},
      {"metrics.audit.quantities.max_friction_ratio", "", "largest per_step[].max_friction_ratio of the settled steps, ratio <= 1.5"},
      {"metrics.audit.quantities.peak_torque", "N·m", "largest per_step[].peak_torque of the settled steps, ratio <= 2"},
      {"metrics.audit.quantities.swing_clearance", "m", "mean per_step[].peak_swing_height of the settled steps, ratio in [0.7, 1.3]"},
      {"metrics.stair_touchdown", "", "zeta0 index of the first touchdown past the stair edge"},
      {"metrics.steps_to_reconverge", "", "steps_to_converge counted from stair_touchdown"},
      {"metrics.zeta0_analytic", "kg·m²/s", "zeta0 of the analytic hybrid replay (seed 002 §5), same layout"},
      {"metrics.zeta0_engine_vs_analytic_max_rel", "", "largest |zeta0 - zeta0_analytic| / |zeta0_analytic| over the steps"},
      {"metrics.zeta0_engine_vs_analytic_steps_compared", "", "steps in that comparison"},
      {"metrics.analytic_failure", "", "why the analytic replay stopped early"},
  };
  return keys;
}

/// The entries below "disturbances": kind (the registered kinds, built-ins
/// first as the observers' blocks), name, keys, and one entry per applied
/// leaf name the registered kinds declare, with its unit (one per name:
/// registration refuses two) and each declaring kind's "kind: meaning",
/// joined by "; ". No entry covers "applied" as a whole, so a leaf no kind
/// declares is one the schema test finds undescribed.
std::vector<SummaryKey> disturbanceKeys() {
  std::vector<SummaryKey> out;
  std::string kinds;
  for (const DisturbanceKind* k : disturbanceKindsBuiltinsFirst()) kinds += (kinds.empty() ? "" : ", ") + k->kind;
  out.push_back({"disturbances[].kind", "", "one of the registered kinds: " + kinds});
  out.push_back({"disturbances[].name", "", "the entry's name (sweeps: disturbance.<name>.<key>)"});
  out.push_back({"disturbances[].keys", "", "every key of the entry with the value the run used (docs/scenarios.md)"});
  const size_t first_leaf = out.size();
  for (const DisturbanceKind* k : disturbanceKindsBuiltinsFirst())
    for (const DisturbanceLeaf& leaf : k->applied) {
      const std::string key = "disturbances[].applied." + leaf.key, meaning = k->kind + ": " + leaf.meaning;
      const auto same = std::find_if(out.begin() + first_leaf, out.end(),
                                     [&](const SummaryKey& e) { return e.key == key; });
      if (same == out.end()) out.push_back({key, leaf.unit, meaning});
      else same->meaning += "; " + meaning;
    }
  return out;
}

}  // namespace

std::vector<std::string> harnessMetricsNames() {
  const std::string prefix = "metrics.";
  std::set<std::string> names;
  for (const SummaryKey& k : harnessKeys())
    if (k.key.compare(0, prefix.size(), prefix) == 0)
      names.insert(k.key.substr(prefix.size(), k.key.find_first_of(".[", prefix.size()) - prefix.size()));
  return {names.begin(), names.end()};
}

const std::vector<SummaryKey>& summaryKeys() {
  static const std::vector<SummaryKey> all = [] {
    const std::vector<SummaryKey>& keys = harnessKeys();
    std::vector<SummaryKey> out = keys;
    // The registered disturbance kinds' entries, after "disturbances".
    const auto at = std::find_if(out.begin(), out.end(), [](const SummaryKey& k) { return k.key == "disturbances"; });
    const std::vector<SummaryKey> disturbances = disturbanceKeys();
    out.insert(at + 1, disturbances.begin(), disturbances.end());
    // The registered observers' blocks, in the registry's order (the built-ins first).
    for (const ObserverType* type : observerTypesInOrder())
      for (const ObserverKey& k : type->keys) out.push_back({observerSummaryKey(*type, k), k.unit, k.meaning});
    // The walking keys are repeated at the top level of summary.json.
    for (const char* k : {"zeta0", "zeta0_predicted", "zeta0_converged", "zeta0_offset", "steps_to_converge",
                          "zeta0_engine_vs_analytic_max_rel", "zeta0_analytic", "per_step", "max_friction_ratio",
                          "min_normal_force", "zeta0_settled", "steps_to_reconverge", "stair_touchdown"})
      for (const SummaryKey& s : keys) {
        const std::string from = std::string("metrics.") + k;
        if (s.key == from || s.key.rfind(from + "[]", 0) == 0)
          out.push_back({s.key.substr(8), s.unit, s.meaning + " (copy of " + s.key + ")"});
      }
    return out;
  }();
  return all;
}

nlohmann::json schemaJson(const std::vector<TraceColumn>& columns) {
  nlohmann::json trace = nlohmann::json::array();
  for (const TraceColumn& c : columns) {
    nlohmann::json j = {{"column", c.name}, {"unit", c.unit}, {"quantity", c.quantity}, {"meaning", c.meaning}};
    if (c.index) j["index"] = c.index;
    if (!c.foot.empty()) j["foot"] = c.foot;
    if (!c.axis.empty()) j["axis"] = c.axis;
    if (!c.joint.empty()) j["joint"] = c.joint;
    if (!c.coordinate.empty()) j["coordinate"] = c.coordinate;
    trace.push_back(j);
  }
  nlohmann::json summary = nlohmann::json::array();
  for (const SummaryKey& k : summaryKeys())
    summary.push_back({{"key", k.key}, {"unit", k.unit}, {"meaning", k.meaning}});
  return {{"schema_version", 1}, {"trace", trace}, {"summary", summary}};
}

}  // namespace fivelink::harness
