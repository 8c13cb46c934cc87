#pragma once
/// The typed result of one run: what each observer measured, the status and
/// the wall time per phase. summary_json.h is the one place that turns it
/// into summary.json (and the metric cells of a sweep's results.csv).
#include <optional>
#include <string>
#include <vector>

#include "harness/config/disturbance_spec.h"
#include "harness/core/run_status.h"
#include "harness/metrics/analytic_replay.h"
#include "harness/metrics/contact_metrics.h"
#include "harness/metrics/gait_audit.h"
#include "harness/metrics/observer_block.h"
#include "harness/metrics/stop_rules.h"
#include "harness/metrics/tracking_metrics.h"
#include "harness/metrics/walking_metrics.h"

namespace fivelink::harness {

/// Wall-clock seconds per phase of a run.
struct PhaseTimes {
  double stepping = 0.0;  ///< setup + the control/engine loop
  double replay = 0.0;    ///< the analytic replay
  double outputs = 0.0;   ///< trace.csv, schema.json, scenario.resolved.toml, summary.json
  double plots = 0.0;     ///< scripts/plots.py
  double renders = 0.0;   ///< frames and the stick diagram
  double total() const { return stepping + replay + outputs + plots + renders; }
};

struct RunSummary {
  std::string name, controller;
  RunStatus status = RunStatus::kCompleted;
  FallCategory fall_category = FallCategory::kNone;
  std::string fall_detail;  ///< the stop rule's text, with time and values
  std::string error;        ///< divergence or error text
  /// With a user MJCF (plant.mjcf): where it differs from plant.robot, one
  /// "link quantity: robot -> mjcf" per quantity (engine/mjcf_robot_check.h).
  std::vector<std::string> plant_model_differences;
  bool user_mjcf = false;
  double duration_s = 0.0;  ///< simulated time
  int steps = 0;            ///< touchdowns
  long engine_steps = 0;
  PhaseTimes wall;
  double mu = 0.0;          ///< the ground's friction coefficient (the LuGre β on Hunt-Crossley ground)
  std::vector<std::string> actuators;
  bool walking = false;
  ContactMetricsResult contact;
  StopResult stop;
  TrackingResult tracking;
  std::optional<WalkingResult> walk;
  /// Walking runs: the gait's predictions beside the plant's values.
  std::optional<GaitAudit> audit;
  /// The blocks of the registered observers that applied to the run
  /// (metrics/observer_registry.h), in the registry's order: summary.json
  /// writes each as "metrics.<name>".
  std::vector<ObserverBlock> observed;
  std::optional<ReplayResult> replay;
  std::vector<DisturbanceRecord> disturbances;  ///< [[disturbance]] entries and what they applied
};

}  // namespace fivelink::harness
