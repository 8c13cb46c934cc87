#include "harness/output/summary_json.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "harness/config/disturbance_kind.h"
#include "harness/output/audit_json.h"
#include "harness/metrics/observer_registry.h"
#include "harness/output/output_schema.h"

namespace fivelink::harness {
namespace {

using nlohmann::json;

// The names this file writes in "metrics" are reserved in the observer
// registry before main(), so an observer that takes one is refused where it
// registers (or, registered first, here), not by the first run that happens
// to write both. This object is linked wherever a summary can be written.
const bool kHarnessMetricsNamesReserved = reserveMetricsNames(harnessMetricsNames());

json perFoot(const std::array<double, 2>& v) { return {{"left", v[0]}, {"right", v[1]}}; }

template <class T>
json orNull(const std::optional<T>& v) {
  return v ? json(*v) : json();
}

json perStep(const WalkingResult& w, const TrackingResult& t) {
  json steps = json::array();
  for (size_t k = 0; k < w.steps.size(); ++k) {
    const StepRecord& s = w.steps[k];
    steps.push_back({{"t_touchdown", s.t_touchdown},
                     {"x_touchdown", s.x_touchdown},
                     {"duration", s.duration},
                     {"length", s.length},
                     {"peak_swing_height", s.peak_swing_height},
                     {"max_friction_ratio", s.max_friction_ratio},
                     {"max_friction_ratio_transfer", s.max_friction_ratio_transfer},
                     // null: no single-support sample in the step
                     {"min_normal_force", s.min_normal_force > 1e299 ? json() : json(s.min_normal_force)},
                     {"stance_slip_mm", s.stance_slip_mm},
                     {"peak_normal_force", s.peak_normal_force},
                     // |τ| per joint by role in that step (the stance ankle is unactuated).
                     {"peak_torque", {{"stance_knee", s.peak_torque[1]},
                                      {"stance_hip", s.peak_torque[2]},
                                      {"swing_hip", s.peak_torque[3]},
                                      {"swing_knee", s.peak_torque[4]}}},
                     {"actuator_work", s.actuator_work},
                     {"zeta0", k + 1 < w.zeta0.size() ? json(w.zeta0[k + 1]) : json()},
                     {"rms_tracking_error_rad",
                      k < t.rms_joint_error_per_step.size() ? json(t.rms_joint_error_per_step[k]) : json()}});
  }
  return steps;
}

void addWalking(json& m, const WalkingResult& w, const TrackingResult& t) {
  m["per_step"] = perStep(w, t);
  m["zeta0"] = w.zeta0;
  m["zeta0_predicted"] = orNull(w.zeta0_predicted);
  m["s_at_touchdown"] = w.s_at_touchdown;
  m["rms_tracking_error_per_step"] = t.rms_joint_error_per_step;
  m["zeta0_converged"] = orNull(w.zeta0_converged);
  m["zeta0_offset"] = orNull(w.zeta0_offset);
  m["steps_to_converge"] = orNull(w.steps_to_converge);
  m["zeta0_settled"] = w.zeta0_settled;
  m["convergence"] = convergenceJson(w);
  m["actuator_work_per_step"] = orNull(w.actuator_work_per_step);
  m["cost_of_transport"] = orNull(w.cost_of_transport);
  m["peak_torque"] = orNull(w.peak_torque);
  if (w.stair) {
    m["stair_touchdown"] = orNull(w.stair_touchdown);
    m["steps_to_reconverge"] = orNull(w.steps_to_reconverge);
  }
}

/// A registered observer's block as "metrics.<name>": its leaves must be
/// the ones it declared (a whole-block entry covers any), so that schema.json
/// describes every key written.
void addObserverBlock(json& m, const ObserverBlock& b) {
  const auto it = observerRegistry().find(b.name);
  if (it == observerRegistry().end())
    throw std::logic_error(fmt::format("summary: block '{}' is not a registered observer's", b.name));
  const ObserverType& type = it->second;
  // Refused at registration already (kHarnessMetricsNamesReserved); kept
  // for a key written here that output_schema.cc does not list.
  if (m.contains(b.name))
    throw std::logic_error(fmt::format("{}: observer '{}' has the name of a key the harness writes in metrics",
                                       type.source_file, b.name));
  bool whole = false;
  std::set<std::string> declared;
  for (const ObserverKey& k : type.keys) {
    if (k.key.empty()) whole = true;
    declared.insert(k.key);
  }
  json block = json::object();
  for (const ObserverLeaf& leaf : b.leaves) {
    if (!whole && !declared.count(leaf.key))
      throw std::logic_error(fmt::format("{}: observer '{}' writes leaf '{}', which it does not declare",
                                         type.source_file, b.name, leaf.key));
    std::visit(
        [&](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>) block[leaf.key] = json();
          else block[leaf.key] = v;
        },
        leaf.value);
  }
  m[b.name] = std::move(block);
}

/// An entry's "applied": its leaves must be the ones its kind declared
/// (DisturbanceKind::applied), so that schema.json describes every key written.
json appliedJson(const DisturbanceRecord& d) {
  const DisturbanceKind* kind = findDisturbanceKind(d.kind);
  if (!kind)
    throw std::logic_error(fmt::format("summary: disturbance '{}' has kind '{}', which is not registered", d.name,
                                       d.kind));
  json applied = json::object();
  for (const auto& entry : d.applied) {  // no structured binding: clang 14 cannot capture one
    const std::string& k = entry.first;
    const double v = entry.second;
    const bool declared = std::any_of(kind->applied.begin(), kind->applied.end(),
                                      [&k](const DisturbanceLeaf& leaf) { return leaf.key == k; });
    if (!declared)
      throw std::logic_error(fmt::format("{}: disturbance kind '{}' writes applied leaf '{}', which it does not declare",
                                         kind->source_file, d.kind, k));
    applied[k] = v;
  }
  return applied;
}

}  // namespace

json metricsJson(const RunSummary& r) {
  json m;
  m["controller"] = r.controller;
  json torque = json::object();
  for (size_t a = 0; a < r.actuators.size() && a < r.tracking.max_abs_ctrl.size(); ++a)
    torque[r.actuators[a]] = r.tracking.max_abs_ctrl[a];
  m["max_abs_torque"] = torque;
  m["chattering"] = r.tracking.chattering;
  const ContactMetricsResult& c = r.contact;
  m["min_normal_force"] = perFoot(c.min_normal_force);
  m["min_normal_force_steady"] = perFoot(c.min_normal_force_steady);
  m["mu"] = r.mu;
  m["max_friction_ratio"] = c.max_friction_ratio;
  m["max_friction_ratio_steady"] = c.max_friction_ratio_steady;
  if (r.walking) m["max_friction_ratio_single_support"] = c.max_friction_ratio_single_support;
  m["foot_slip_mm"] = perFoot(c.foot_slip_mm);
  if (!r.walking) m["foot_lift_mm"] = perFoot(c.foot_lift_mm);
  m["max_penetration_mm"] = perFoot(c.max_penetration_mm);
  m["mean_loaded_penetration_mm"] = perFoot(c.mean_loaded_penetration_mm);
  m["min_hip_height"] = r.stop.min_hip_height;
  m["max_torso_deviation_rad"] = r.stop.max_torso_deviation_rad;
  const TrackingResult& t = r.tracking;
  if (t.has_joint_errors && !r.walking) {
    m["max_abs_joint_error_rad"] = t.max_abs_joint_error_rad;
    m["rms_joint_error_rad"] = t.rms_joint_error_rad;
  }
  for (const CoordinateError& e : t.coordinates) {
    m["max_abs_error"][e.coordinate] = e.max_abs;
    m["rms_error"][e.coordinate] = e.rms;
  }
  if (r.walk) addWalking(m, *r.walk, t);
  if (r.audit) m["audit"] = auditJson(*r.audit);
  if (r.replay) {
    m["zeta0_analytic"] = r.replay->zeta0_analytic;
    m["zeta0_engine_vs_analytic_max_rel"] = r.replay->max_rel;
    m["zeta0_engine_vs_analytic_steps_compared"] = r.replay->steps_compared;
    if (!r.replay->failure.empty()) m["analytic_failure"] = r.replay->failure;
  }
  for (const ObserverBlock& b : r.observed) addObserverBlock(m, b);
  return m;
}

json summaryJson(const RunSummary& r) {
  json j;
  j["scenario"] = r.name;
  j["status"] = toString(r.status);
  j["fall_category"] = r.status == RunStatus::kFell ? json(toString(r.fall_category)) : json();
  if (!r.fall_detail.empty()) j["fall_detail"] = r.fall_detail;
  if (!r.error.empty()) j["error"] = r.error;
  if (r.user_mjcf) j["plant_model_differences"] = r.plant_model_differences;
  j["duration_s"] = r.duration_s;
  j["steps"] = r.steps;
  j["engine_steps"] = r.engine_steps;
  j["wall_time_s"] = r.wall.total();
  j["wall_time_per_phase_s"] = {{"stepping", r.wall.stepping},
                                {"replay", r.wall.replay},
                                {"outputs", r.wall.outputs},
                                {"plots", r.wall.plots},
                                {"renders", r.wall.renders}};
  j["real_time_factor_stepping"] = r.wall.stepping > 0 ? r.duration_s / r.wall.stepping : 0.0;
  j["metrics"] = metricsJson(r);
  const json& m = j["metrics"];
  j["mu"] = r.mu;  // the plots' friction-cone line
  if (!r.disturbances.empty()) {
    json list = json::array();
    for (const DisturbanceRecord& d : r.disturbances) {
      json keys = json::object();
      for (const auto& entry : d.values) {  // no structured binding: clang 14 cannot capture one
        const std::string& k = entry.first;
        std::visit(
            [&](const auto& x) {
              if constexpr (!std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) keys[k] = x;
            },
            entry.second);
      }
      list.push_back({{"kind", d.kind}, {"name", d.name}, {"keys", keys}, {"applied", appliedJson(d)}});
    }
    j["disturbances"] = list;
  }
  if (r.walk) {
    for (const char* k : {"zeta0", "zeta0_predicted", "zeta0_converged", "zeta0_offset", "steps_to_converge",
                          "zeta0_engine_vs_analytic_max_rel", "zeta0_analytic", "per_step", "max_friction_ratio",
                          "min_normal_force", "zeta0_settled", "steps_to_reconverge", "stair_touchdown"})
      if (m.contains(k)) j[k] = m[k];
  }
  return j;
}

}  // namespace fivelink::harness
