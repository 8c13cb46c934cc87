#pragma once
/// Analytic closed loop for the DSP (no engine): the TRUE model's
/// constrained dynamics, KKT form of seed 000 (2), integrated with RK4 at a
/// fixed step dt, torques held over each step (zero-order hold at the
/// control rate = 1/dt). Used by the tests and as the analytic reference for
/// the MuJoCo runs (seed 000 §IV).
///
/// Start: on the reference, θ(0) = IK(p_d(0)), θ̇(0) = [R; J]⁻¹[ṗ_d(0); 0]
/// on the true model. Metrics carry the summary.json names of the engine runs.
#include <vector>

#include "controllers/dsp/dsp_controller.h"
#include "gait/dsp/dsp_reference.h"

namespace fivelink::controllers {

struct DspAnalyticLoopOptions {
  double dt = 1e-4;              ///< s, integration and control step, (0, 0.01]
  double duration = -1.0;        ///< s; ≤ 0 means the reference's duration
  double baumgarte_rate = 20.0;  ///< 1/s, constraint-drift stabilisation (0 = none)
  int record_every = 10;         ///< trace decimation (steps); 0 = no trace
};

struct DspTraceSample {
  double t = 0.0;
  Vec3 p = Vec3::Zero(), p_d = Vec3::Zero(), s = Vec3::Zero();
  Vec5 theta = Vec5::Zero();
  Vec5 tau_joint = Vec5::Zero();
  model::Vec2 f_lead = model::Vec2::Zero(), f_rear = model::Vec2::Zero();  ///< N, world
};

struct DspRunMetrics {
  Vec3 max_abs_error = Vec3::Zero();   ///< |p − p_d| max over the run (m, m, rad)
  Vec3 rms_error = Vec3::Zero();
  Vec5 max_abs_torque = Vec5::Zero();  ///< per joint, N·m (engine order)
  double min_normal_force_lead = 0.0, min_normal_force_rear = 0.0;  ///< N
  double max_friction_ratio_lead = 0.0, max_friction_ratio_rear = 0.0;  ///< |F_x|/F_y
  double max_friction_ratio = 0.0;     ///< the μ the run needed
  double chattering = 0.0;             ///< Σ_joints Σ_k |τ(k+1) − τ(k)| / duration, N·m/s
  double max_condition_number = 0.0;   ///< of [R; J] (true model) along the run
  double max_constraint_violation = 0.0;  ///< |Φ|, m
  /// max |τ_lead ankle| / F_n,lead (m): how far from the ankle the leading
  /// foot's centre of pressure must lie (a real foot must be that long).
  double max_lead_cop_offset = 0.0;
  int steps = 0;
};

struct DspRunResult {
  DspRunMetrics metrics;
  std::vector<DspTraceSample> trace;
};

/// θ(0) = IK(p_d(0)), θ̇(0) = [R; J]⁻¹[ṗ_d(0); 0] on `truth` (the start
/// state of every run, also for the engine).
model::ChainState initialDspState(const model::DspModel& truth, const gait::DspReference& reference);

/// Closes the loop between `controller` and the true model `truth`. The
/// measurement is exact: θ, θ̇, p = p(θ), ṗ = R θ̇ of the true model.
/// Throws std::invalid_argument on bad options, std::runtime_error when the
/// state becomes non-finite.
DspRunResult runDspAnalyticLoop(const model::DspModel& truth, const DspController& controller,
                                const gait::DspReference& reference,
                                const DspAnalyticLoopOptions& options = {});

}  // namespace fivelink::controllers
