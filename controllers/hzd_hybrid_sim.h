#pragma once
/// Analytic hybrid simulation of the pinned-foot five-link biped under the HZD
/// output law (hzd_output_law.h), rigid contact: RK4 of
///   D(θ)θ̈ + C(θ,θ̇)θ̇ + G(θ) = S τ_joint      (seed 000 Appendix, absolute angles)
/// with the law evaluated at every RK4 stage, until the swing foot reaches
/// y = 0 moving down past mid-step (located to 1e-15 s by bisection on the
/// last step); then model::rigidImpact and relabelling (seed 002 eqs. 4–6).
/// The law has no state of its own, so nothing is reset at impact. Stance
/// foot pinned: slip and lift-off are the gait's domain checks, not modelled.
#include <string>
#include <vector>

#include "controllers/hzd_output_law.h"

namespace fivelink::controllers {

struct HzdSimOptions {
  double dt = 1e-3;            ///< RK4 step (s), (0, 0.05]
  int steps = 10;              ///< impacts to simulate, [1, 10000]
  double max_step_time = 5.0;  ///< a step longer than this is a failure (s)
  double min_hip_height = 0.3; ///< below this the robot has fallen (m)
  double min_impact_s = 0.5;   ///< touchdowns at phase s below this are ignored (scuffing at lift-off)
};

struct HzdSimStep {
  model::Leg stance = model::Leg::kLeft;
  double sigma_plus = 0.0;   ///< σ just after the previous impact (our sign), kg·m²/s
  double sigma_minus = 0.0;  ///< σ just before this step's impact
  double duration = 0.0;     ///< s
  double s_at_impact = 0.0;  ///< phase s(q) at touchdown
  double max_abs_output = 0.0;  ///< max ‖y‖∞ over the step at the RK4 steps (rad)
  double max_abs_torque = 0.0;  ///< N·m
};

struct HzdSimResult {
  std::vector<HzdSimStep> steps;
  bool ok = true;
  std::string failure;
  std::vector<double> sigma_after;  ///< σ after each impact: sigma_after[k] starts step k+1
};

/// From pinned-chain state x0 (stance leg `stance0`, foot at the origin).
/// `plant` is the true model; the law carries its believed one.
HzdSimResult simulateHzd(const model::FiveLinkModel& plant, const HzdOutputLaw& law, const model::ChainState& x0,
                         model::Leg stance0, const HzdSimOptions& options = {});

}  // namespace fivelink::controllers
