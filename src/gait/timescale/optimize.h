#pragma once
/// Stable-gait optimisation, seed 002 §3.2: minimise the work J of eq. (32)
/// over quintic time-scale trajectories (34) subject to
///  - q(1/2), q(1) by inverse kinematics from the posture file's hip and
///    swing-heel positions and torso angles (Table 2 by default,
///    gait/posture_spec.h), fixed or (free_postures) free within its bounds;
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

#include <vector>

#include "gait/timescale/gait_analysis.h"
#include "gait/inverse_kinematics.h"
#include "gait/posture_spec.h"

namespace fivelink::gait {

/// Decision-vector length: 11 with fixed postures, 19 with free ones.
int decisionSize(bool free_postures);

struct OptimizeOptions {
  /// Boundary postures and step length (loadPostureSpec(...).atStep(L));
  /// required: validate() rejects an unloaded spec.
  PostureSpec postures;
  /// Free the 8 posture coordinates within postures.bounds (else fixed).
  bool free_postures = false;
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
  /// Warm start (decision vector, see header; decisionSize entries, or 11
  /// with free postures to start from postures' values); default:
  /// straight-line slopes at the file's postures.
  std::optional<Eigen::VectorXd> x0;
  int panels = 40;               ///< quadrature/sampling panels during optimisation (even)
  int max_evals = 3000;          ///< SLSQP iteration limit
  double xtol_rel = 1e-8;
  void validate() const;
};

struct OptimizeResult {
  TimeScaleTrajectory trajectory;
  Eigen::VectorXd x;               ///< final decision vector (see header)
  GaitTargets targets;             ///< the postures of the result
  /// Constraints within 1e-3 (scaled, ~0.1 % of their unit) of their bound
  /// at the optimum, and free posture coordinates at a bound (by name).
  std::vector<std::string> active;
  double sdot0 = 0.0;              ///< ṡ0 on the orbit (1/s)
  double objective = 0.0;          ///< J at the optimum, optimisation grid (J)
  double max_violation = 0.0;      ///< largest constraint violation at the optimum (scaled)
  std::string status;              ///< NLopt result name
  int iterations = 0;              ///< objective evaluations by the solver
  double seconds = 0.0;
};

/// Trajectory for the first 11 entries of decision vector x (see header)
/// through the given postures.
TimeScaleTrajectory trajectoryFromDecision(const model::FiveLinkModel& model,
                                           const GaitTargets& targets, const Eigen::VectorXd& x);

OptimizeResult optimizeGait(const model::FiveLinkModel& model, const OptimizeOptions& options);

}  // namespace fivelink::gait
