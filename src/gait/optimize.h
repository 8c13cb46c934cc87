#pragma once
/// Stable-gait optimisation, seed 002 §3.2: minimise the work J of eq. (32)
/// over quintic time-scale trajectories (34) subject to
///  - q(1/2), q(1) from Table 2 by inverse kinematics, torso upright;
///  - q(0) = E q(1) + d (relabelling);
///  - q'(0) ṡ0 = E Δ q'(1) ṡ1 (impact velocity condition);
///  - forward motion (14), no slip / no lift-off (30) with margin,
///    knee limits, swing-foot clearance, stability (22), domain (31).
///
/// Parametrisation (exact equality constraints): each joint's quintic is
/// fixed by q(0), q(1/2), q(1), q'(0), q'(1/2), q'(1). The positions come from
/// the IK and relabelling; the decision vector is x = (q'(1) ∈ R⁵, λ,
/// q'(1/2) ∈ R⁵) with q'(0) = λ E Δ(q(1)) q'(1). The velocity condition then
/// holds with ṡ0 = ṡ1/λ, where ṡ1 follows from eq. (26) on the orbit η*, so
/// the seed's decision variable ṡ0 is determined by (x, η*) and reported.
/// Solver: NLopt LD_SLSQP with forward-difference gradients (deterministic).
#include <optional>
#include <string>

#include "gait/gait_analysis.h"
#include "gait/inverse_kinematics.h"

namespace fivelink::gait {

struct OptimizeOptions {
  double step_length = 0.35;     ///< m, (0, 0.6]
  double mu = 0.5;               ///< μ_s of eq. (30), (0, 10]
  double mu_margin = 0.05;       ///< design for |F_t| ≤ (μ − margin) F_n, [0, μ)
  double min_normal_force_frac = 0.2;  ///< F_n ≥ frac·m g on D-range [0, 1)
  double max_delta_zeta_sq = 0.95;     ///< Δζ² ≤ this, (0, 1)
  /// D_p must contain [lo·η*, hi·η*] (ζ² margin and friction): the
  /// steps-to-converge starts 0.5η* and 1.5η* are then valid initial states.
  double domain_lo_factor = 0.5, domain_hi_factor = 1.5;
  double min_forward = 0.5;      ///< B⊥Dq' ≥ this (kg·m²), eq. (14) margin
  double min_knee = 0.02;        ///< knee flexion in [min_knee, π − min_knee] (rad)
  double clearance = 0.01;       ///< swing foot y ≥ clearance·4s(1−s) (m)
  double max_torso = 0.3;        ///< |θ3| ≤ this along the step (rad)
  /// Objective: true = J of eq. (32) literally, ∫|q'ᵀτ_gen| ds (net power);
  /// false = ∫Σ_j|ω'_j u_j| ds (absolute actuator work, no cancellation).
  bool literal_work = false;
  /// Warm start (decision vector, see header); default: straight-line slopes.
  std::optional<Eigen::Matrix<double, 11, 1>> x0;
  int panels = 40;               ///< quadrature/sampling panels during optimisation (even)
  int max_evals = 3000;          ///< SLSQP iteration limit
  double xtol_rel = 1e-8;
  void validate() const;
};

struct OptimizeResult {
  TimeScaleTrajectory trajectory;
  Eigen::Matrix<double, 11, 1> x;  ///< final decision vector (see header)
  double sdot0 = 0.0;              ///< ṡ0 on the orbit (1/s)
  double objective = 0.0;          ///< J at the optimum, optimisation grid (J)
  double max_violation = 0.0;      ///< largest constraint violation at the optimum (scaled)
  std::string status;              ///< NLopt result name
  int iterations = 0;              ///< objective evaluations by the solver
  double seconds = 0.0;
};

/// Trajectory for decision vector x (see header) and the Table 2 targets.
TimeScaleTrajectory trajectoryFromDecision(const model::FiveLinkModel& model,
                                           const GaitTargets& targets,
                                           const Eigen::Matrix<double, 11, 1>& x);

OptimizeResult optimizeGait(const model::FiveLinkModel& model, const OptimizeOptions& options);

}  // namespace fivelink::gait
