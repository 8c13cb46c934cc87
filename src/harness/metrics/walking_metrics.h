#pragma once
/// Walking metrics, evaluated by the harness from the engine's state: one
/// record per step (duration, length, touchdown x, swing height, friction,
/// normal force, slip, torque peaks), ζ0 just after every touchdown on the
/// TRUE plant model (seed 002 eq. (24): ζ = angular momentum about the
/// stance foot), its Poincaré prediction ζ0*, convergence and the stair's
/// re-convergence.
#include <array>
#include <optional>
#include <vector>

#include "gait/return_map_fit.h"
#include "gait/steps_to_converge.h"
#include "harness/core/step_observer.h"
#include "harness/metrics/contact_metrics.h"
#include "model/five_link_model.h"

namespace fivelink::harness {

struct StepRecord {
  double t_touchdown = 0.0, duration = 0.0, length = 0.0;
  double x_touchdown = 0.0;        ///< world x of the foot that landed, m
  double peak_swing_height = 0.0;  ///< m above the stance foot
  /// Stance foot in single support (swing foot off the ground), after settle.
  double max_friction_ratio = 0.0, min_normal_force = 1e300;
  /// Either loaded foot while both feet touch the ground (the weight transfer
  /// around a touchdown): the transfer at the step's start (the old stance
  /// foot leaving, after the detection) and at its end (the new foot landing,
  /// before the detection).
  double max_friction_ratio_transfer = 0.0;
  double stance_slip_mm = 0.0;
  double peak_normal_force = 0.0;  ///< N, either foot (the touchdown impact peak), after settle
  std::array<double, 5> peak_torque{};  ///< |τ| per joint (chain order of the step)
  /// J: ∫ Σ_j |τ_j ω_j| dt over the step, ω = Sᵀθ̇ the joint rates
  /// (S = model::jointTorqueMap()), the positive and negative work of every
  /// actuator counted (the gait design's actuator work, measured on the plant).
  double actuator_work = 0.0;
};

struct WalkingResult {
  std::vector<StepRecord> steps;
  /// zeta0[0]: the start; zeta0[k], k >= 1: just after touchdown k. Our sign
  /// (forward rotation positive).
  std::vector<double> zeta0;
  std::vector<double> s_at_touchdown;  ///< the controller's phase at each touchdown (if it has one)
  std::optional<double> zeta0_predicted;  ///< ζ0* of the gait's Poincaré map
  std::optional<double> rate_predicted;   ///< the map's slope at ζ0* (Δζ², δ²_zero), if predicted
  /// The measured return map of ζ0 (gait/return_map_fit.h): fixed point,
  /// rate, their standard errors, steps_to_converge or why it is null.
  gait::ReturnMapFit convergence;
  /// convergence.fixed_point, and (converged − predicted)/predicted.
  std::optional<double> zeta0_converged, zeta0_offset;
  bool zeta0_settled = false;           ///< steps_to_converge exists
  std::optional<int> steps_to_converge; ///< convergence.steps_to_converge
  bool stair = false;                   ///< the scenario has a stair
  std::optional<int> stair_touchdown;   ///< first touchdown past the stair edge
  std::optional<int> steps_to_reconverge;
  /// Over the walked steps (none: nullopt): mean actuator work per step (J),
  /// cost of transport Σ work / (m g Σ length) (1, m the plant's total
  /// mass), the largest |τ| of any joint in any step (N·m).
  std::optional<double> actuator_work_per_step, cost_of_transport, peak_torque;
};

/// The counting rule shared with the Poincaré prediction (gait/steps_to_converge.h).
using gait::stepsToConverge;

/// The relative band of steps_to_converge and steps_to_reconverge (and the
/// card's recovery counts): |ζ0 − ζ0*| ≤ 2 % of the measured fixed point,
/// the tolerance of seed 002's "converges in about 4 steps" as this project
/// reads it (docs/metrics.md "Convergence").
inline constexpr double kConvergenceBand = 0.02;

class WalkingMetrics final : public StepObserver {
 public:
  /// `truth`: the plant's own parameters (ζ0 is measured, not believed).
  /// `stair_x`: x of the stair edge, or nullopt. `max_steps` sizes buffers.
  /// `rate_predicted`: the gait's predicted return-map slope, or nullopt.
  WalkingMetrics(const model::FiveLinkModel& truth, const ContactMetrics& contact, std::optional<double> zeta0_predicted,
                 std::optional<double> rate_predicted, std::optional<double> stair_x, int phase_signal,
                 int max_steps);
  void onStart(const StepSample& initial) override;
  void onStep(const StepSample& sample) override;
  void onTouchdown(const TouchdownEvent& event) override;
  int touchdowns() const { return static_cast<int>(steps_.size()); }
  /// `fell`: no convergence claim for a run that did not complete.
  WalkingResult result(bool fell) const;

 private:
  const model::FiveLinkModel& truth_;  // owned by the session, which outlives its observers
  const ContactMetrics& contact_;
  std::optional<double> zeta0_predicted_, rate_predicted_, stair_x_;
  int phase_signal_;  ///< index of the controller's phase signal, -1 if none
  std::vector<StepRecord> steps_;
  std::vector<double> zeta0_, s_at_touchdown_;
  StepRecord current_;
  double step_start_t_ = 0.0, step_start_x_ = 0.0;
  double last_t_ = 0.0;  ///< time of the last sample (the work's dt)
  model::Mat5 joint_map_;  ///< S of model::jointTorqueMap()
  int stair_touchdown_ = -1;
};

}  // namespace fivelink::harness
