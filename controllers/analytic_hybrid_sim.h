#pragma once
/// Analytic hybrid simulation of the pinned-foot five-link biped under the
/// time-scale tracker (seed 002 §5, rigid contact): RK4 of
///   D(θ)θ̈ + C(θ,θ̇)θ̇ + G(θ) = S τ_joint,  ṡ' = s̈        (seed eqs. 1, 40)
/// with the controller evaluated at every RK4 stage (continuous-time law),
/// until the swing foot reaches y = 0 moving down (located to 1e-12 m by
/// bisection on the last step); then model::rigidImpact (eqs. 4–6), legs
/// relabelled, controller reset (TimeScaleTracker::resetAtImpact).
/// Stance foot pinned: no slip or lift-off is modelled (the gait's domain
/// checks those). Units: s, m, rad.
#include <string>
#include <vector>

#include "controllers/time_scale_tracker.h"

namespace fivelink::controllers {

struct HybridSimOptions {
  double dt = 1e-3;            ///< RK4 step (s), (0, 0.05]
  int steps = 10;              ///< impacts to simulate, [1, 10000]
  double max_step_time = 5.0;  ///< a step longer than this is a failure (s)
  double min_hip_height = 0.3; ///< below this the robot has fallen (m)
  double min_impact_s = 0.5;   ///< impacts with s below this are ignored (foot scuffing at lift-off)
};

struct HybridStep {
  model::Leg stance = model::Leg::kLeft;  ///< stance leg during this step
  double zeta0 = 0.0;        ///< ζ just after the previous impact (our sign), kg·m²/s
  double zeta_minus = 0.0;   ///< ζ just before this step's impact
  double duration = 0.0;     ///< s
  double s_at_impact = 0.0;  ///< controller s when the swing foot touched down
  double max_abs_error = 0.0;  ///< max |q_d(s) − θ| over the step (rad)
  double max_abs_torque = 0.0; ///< max |τ_joint| (N·m)
  model::Vec2 foot_W = model::Vec2::Zero();  ///< world position of this step's stance foot
};

struct HybridSimResult {
  std::vector<HybridStep> steps;  ///< completed steps (each ends with an impact)
  bool ok = true;
  std::string failure;            ///< why the run stopped early
  /// ζ after each impact: zeta0_after[k] starts step k+1.
  std::vector<double> zeta0_after;
};

/// Simulates from pinned-chain state x0 (stance leg `stance0`, foot at the
/// world origin) and controller state cs0. `plant` is the true model; the
/// tracker carries its own believed model.
HybridSimResult simulateHybrid(const model::FiveLinkModel& plant, const TimeScaleTracker& tracker,
                               const model::ChainState& x0, model::Leg stance0,
                               const TimeScaleState& cs0, const HybridSimOptions& options = {});

}  // namespace fivelink::controllers
