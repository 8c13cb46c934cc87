#pragma once
/// HZD gait design (docs/hzd.md "Design"): minimise the integral of squared
/// joint torque per unit distance on the periodic orbit of the zero dynamics,
///   J = ∫ Σ_j u_j² dt / L,
/// over θ⁻ and the Bézier columns α_2 .. α_M; θ⁺, α_0, α_1 follow by hybrid
/// invariance (gait/hzd/hzd_invariance.h). Constraints, on the orbit at ζ2⁻*:
///  - 0 < δ²_zero ≤ max_delta_sq, and ζ2⁺* ≥ (1 + fixed_point_margin) V_max
///    in the smooth form δ²V⁻ + (1 − δ²)V_max ≤ −margin·δ²|V⁻|, also from
///    σ⁺ = domain_lo_factor·σ⁺* (so the step from there completes), and the
///    friction domain holding [lo², hi²]·ζ2⁻*;
///  - F_n ≥ min_normal_force_frac·m g, |F_t|/F_n ≤ μ − mu_margin in single
///    support and |Λ_t|/Λ_n ≤ μ − mu_margin at impact, the old stance foot lifting off;
///  - swing foot y ≥ clearance·4s(1 − s) at every interior sample; knees in
///    (min_knee, π − min_knee); the phase advancing (I(θ) ≥ half the start's);
///  - |u_j| ≤ torque_limit when finite;
///  - the swing foot on the ground at θ⁻ and either the step length L or the
///    speed V (equalities).
/// Start: fitHzdToTimeScale() on a time-scale gait of the same robot.
/// Solver: NLopt LD_SLSQP with forward-difference gradients (deterministic).
#include <limits>
#include <string>
#include <vector>

#include "gait/hzd/hzd_gait_file.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "model/robot_file.h"

namespace fivelink::gait {

struct HzdDesignOptions {
  int degree = 7;             ///< Bézier degree M, [4, 12]
  double step = 0.0;          ///< step length L (m); 0 = the start gait's (unless speed is set)
  double speed = 0.0;         ///< walking speed V (m/s); 0 = not constrained
  double mu = 0.5;            ///< μ_s, (0, 10]
  double mu_margin = 0.05;    ///< [0, μ)
  double min_normal_force_frac = 0.2;  ///< [0, 1)
  double max_delta_sq = 0.95;          ///< (0, 1)
  double fixed_point_margin = 0.1;     ///< ζ2⁺* ≥ (1 + margin)·V_max, [0, 10]
  /// The map's domain must hold the starts σ⁺ = lo·σ⁺* and hi·σ⁺* (the
  /// steps-to-converge starts): lo²ζ2⁺* ≥ (1 + margin)·V_max, and the
  /// friction/lift-off interval contains [lo², hi²]·ζ2⁻*. (0, 1] and [1, 3].
  double domain_lo_factor = 0.8, domain_hi_factor = 1.2;
  double clearance = 0.01;    ///< m, [0, 0.5]
  double min_knee = 0.02;     ///< rad, [0, 1.5)
  double torque_limit = std::numeric_limits<double>::infinity();  ///< N·m
  int panels = 40;            ///< analysis panels during the design (even, [8, 2000])
  int max_evals = 3000;       ///< [1, 1e6]
  void validate() const;      ///< throws std::invalid_argument naming the option and its range
};

struct HzdDesign {
  HzdGaitFile file;       ///< the designed gait, `predicted` and `solver` blocks filled in
  HzdAnalysis analysis;   ///< at 200 panels
  std::string status;     ///< NLopt result name
  int evaluations = 0;
  double seconds = 0.0;
  double max_violation = 0.0;  ///< largest scaled constraint violation at the result
  double start_cost = 0.0, cost = 0.0;  ///< J of the fitted start and of the result (N²·m·s)
};

/// `start` is a time-scale gait of `robot` (its pre-impact posture and step).
HzdDesign designHzdGait(const model::RobotDescription& robot, const GaitFile& start, const std::string& start_path,
                        const HzdDesignOptions& options);

}  // namespace fivelink::gait
