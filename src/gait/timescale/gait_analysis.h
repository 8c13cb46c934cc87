#pragma once
/// Everything seed 002 §3 derives from a time-scale gait, evaluated on the
/// periodic orbit η = η*: φ2 by quadrature (eq. 15), Δζ (eq. 12), the
/// Poincaré map (18)–(22) and its domain (19), (31), ṡ², s̈ (26)–(27),
/// torques (33), ground reaction (23)–(29), work (32), the forward-motion
/// margin (14), swing-foot clearance and knee flexion.
#include <limits>
#include <string>
#include <vector>

#include "gait/timescale/gait_dynamics.h"
#include "gait/poincare.h"

namespace fivelink::gait {

struct AnalysisOptions {
  int panels = 200;    ///< uniform panels in s for φ2 (5-point Gauss–Legendre each), [4, 1e5], even
  double mu = 0.5;     ///< static friction coefficient μ_s of eq. (30), (0, 10]
  /// Evaluate the along-gait quantities (ṡ², forces, torques, work) at this
  /// η instead of η* (NaN: at η*). The optimiser uses it while η* is undefined.
  double eta = std::numeric_limits<double>::quiet_NaN();
  /// Throws std::invalid_argument naming the option and its range.
  void validate() const;
};

/// One sample s_k = k / panels of the gait on the orbit η = η* (or options.eta).
struct GaitSample {
  GaitGeometry geo;
  GaitPoint dyn;        ///< at ṡ² from eq. (26) with η = η*
  double phi2 = 0.0;    ///< φ2(s_k) (kg·m²/s)²
  double zeta = 0.0;    ///< ζ(s_k) = √(ζ0*² − φ2), our sign (kg·m²/s)
  /// F(η) = force_eta0 + η·force_eta1 (N): the reaction is affine in η.
  Vec2 force_eta0 = Vec2::Zero(), force_eta1 = Vec2::Zero();
};

struct GaitAnalysis {
  // ---- unactuated dynamics and Poincaré map -------------------------------
  double delta_zeta = 0.0;      ///< Δζ (eq. 12)
  double delta_zeta_sq = 0.0;   ///< Δζ²
  double phi2_1 = 0.0;          ///< φ2(1) (eq. 15), (kg·m²/s)²
  double phi2_1_error = 0.0;    ///< |φ2(1; N panels) − φ2(1; N/2 panels)|, error estimate
  double phi2_max = 0.0, s_phi2_max = 0.0;
  PoincareMap map;
  double eta_star = 0.0;        ///< η* (eq. 21), (kg·m²/s)²
  double zeta0_star = 0.0;      ///< ζ0* = +√(Δζ²η*), our sign (forward > 0); the seed's is −ζ0*
  double zeta1_star = 0.0;      ///< ζ*(s = 1) = +√η*, our sign
  double sdot0 = 0.0, sdot1 = 0.0;  ///< ṡ at s = 0+ and 1− on the orbit (1/s)
  double step_time = 0.0;       ///< ∫ ds/ṡ over the step on the orbit (s)
  bool stable = false;          ///< Δζ² < 1
  bool eta_star_in_domain = false;
  double domain_margin = 0.0;   ///< Δζ²η* − max φ2 (eq. 22 second part), (kg·m²/s)²
  double domain_lo = 0.0, domain_hi = 0.0;  ///< D_p as an η-interval (eq. 31)
  // ---- physical margins on the orbit --------------------------------------
  double max_friction_ratio = 0.0;  ///< max |F_t|/F_n
  double min_normal_force = 0.0;    ///< min F_n (N)
  double max_normal_force = 0.0;
  double forward_margin = 0.0;      ///< min_s B⊥Dq' (our sign; eq. 14 needs > 0), kg·m²
  double min_interior_clearance = 0.0;  ///< min swing-foot height over samples in (0, 1) (m)
  double peak_clearance = 0.0, s_peak_clearance = 0.0;  ///< max swing-foot height (m) and where
  double min_knee_flexion = 0.0, max_knee_flexion = 0.0;  ///< over both knees (rad)
  double work = 0.0;            ///< J = ∫|q'ᵀτ_gen| ds (eq. 32), J per step
  double actuator_work = 0.0;   ///< ∫ Σ_j |ω'_j u_j| ds, J per step
  double max_abs_torque = 0.0;  ///< max |u_j| over the step (N·m)
  Vec2 impact_impulse = Vec2::Zero();  ///< Λ on the new stance foot at impact on the orbit (N·s)
  double impact_friction_ratio = 0.0;  ///< |Λ_t|/Λ_n: the foot sticks at impact if < μ (H1)
  double liftoff_velocity = 0.0;  ///< old stance foot's vertical velocity just after impact (m/s), > 0 (H3)
  // ---- periodicity checks (the gait file's equality constraints) ----------
  double relabel_residual = 0.0;   ///< ‖q(0) − (E q(1) + d)‖∞ (rad)
  double impact_velocity_residual = 0.0;  ///< ‖q'(0)ṡ0 − EΔq'(1)ṡ1‖∞ / ‖EΔq'(1)ṡ1‖∞
  std::vector<GaitSample> samples;  ///< panels + 1 samples, s = 0 .. 1
};

/// Analyses `traj` for the chain rooted at `stance`. Never throws for a bad
/// gait: failures show up as flags/margins (non-finite when undefined).
GaitAnalysis analyzeGait(const model::FiveLinkModel& model, const TimeScaleTrajectory& traj,
                         const AnalysisOptions& options = {},
                         model::Leg stance = model::Leg::kLeft);

/// φ2 on the uniform grid s_k = k/panels by composite 5-point Gauss–Legendre
/// (seed eq. 15); out has panels + 1 entries, out[0] = 0.
void phi2OnGrid(const GaitDynamics& dyn, int panels, std::vector<double>& out);

/// Conditions that `gait analyze` requires (seed 002 §3, eqs. (14), (22), (31)): Δζ² < 1,
/// η* ∈ D_p, max |F_t|/F_n < μ, min F_n > 0, forward margin > 0, interior
/// clearance > 0, knees in (0, π), impact impulse inside the friction cone,
/// old stance foot lifting off, periodic to 1e-6. Returns one line per failure.
std::vector<std::string> gaitFailures(const GaitAnalysis& a, double mu);

}  // namespace fivelink::gait
