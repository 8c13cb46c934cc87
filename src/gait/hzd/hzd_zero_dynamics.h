#pragma once
/// The hybrid zero dynamics of an HZD gait and its restricted Poincaré map
/// (docs/hzd.md "The restricted Poincaré map"; Westervelt, Grizzle and
/// Koditschek 2003, §IV–V), for the chain rooted at `stance`:
///  - coordinates (θ, σ), σ = B⊥D(q)q̇ the angular momentum about the stance
///    foot (the project's ζ, forward > 0, model::ChainModel::zeta);
///  - on the manifold q = q(θ), q̇ = λ(θ)θ̇, so σ = I(θ)θ̇ with I = B⊥D(q)λ
///    (1/κ1 of the paper), and σ̇ = −B⊥G(q) (κ2);
///  - ζ2 = σ²/2 obeys dζ2/dθ = −I(θ) B⊥G(q(θ)), so along a step
///    ζ2(θ) = ζ2⁺ − V_zero(θ),  V_zero(θ) = ∫_{θ⁺}^{θ} I(ξ) B⊥G(q(ξ)) dξ;
///  - impact: σ⁺ = δ_zero σ⁻, δ_zero = B⊥D(q⁺) q̇⁺ / B⊥D(q⁻) λ⁻ (per unit θ̇⁻);
///  - the map on ζ2⁻ (just before impact): ρ(ζ2⁻) = δ²_zero ζ2⁻ − V_zero(θ⁻),
///    defined while δ²_zero ζ2⁻ > V_max = max_{[θ⁺, θ⁻]} V_zero (the step completes);
///  - fixed point ζ2⁻* = −V_zero(θ⁻)/(1 − δ²_zero); it exists and is
///    exponentially stable iff 0 < δ²_zero < 1 and
///    δ²_zero/(1 − δ²_zero)·V_zero(θ⁻) + V_max < 0, i.e. ζ2⁺* = δ²_zero ζ2⁻* > V_max.
/// The ground reaction and torques on the orbit are affine in ζ2, so the
/// friction and lift-off conditions bound the domain from both sides, as
/// eq. (31) of seed 002 does for its map.
#include <limits>
#include <string>
#include <vector>

#include "gait/hzd/hzd_gait.h"
#include "gait/poincare.h"
#include "model/five_link_model.h"

namespace fivelink::gait {

struct HzdAnalysisOptions {
  int panels = 200;  ///< uniform panels in θ (5-point Gauss–Legendre each for V_zero), even, [4, 1e5]
  double mu = 0.5;   ///< static friction μ_s, (0, 10]
  /// Evaluate the orbit quantities at this ζ2⁻ instead of ζ2⁻* (NaN: at ζ2⁻*).
  double zeta2_minus = std::numeric_limits<double>::quiet_NaN();
  void validate() const;  ///< throws std::invalid_argument naming the option and its range
};

/// One sample θ_k = θ⁺ + k(θ⁻ − θ⁺)/panels on the orbit.
struct HzdSample {
  double theta = 0.0, s = 0.0;
  Vec5 q = Vec5::Zero(), lambda = Vec5::Zero();
  double inertia = 0.0;   ///< I(θ) = B⊥D(q)λ, σ per θ̇ (kg·m²)
  double v_zero = 0.0;    ///< V_zero(θ), in the units of ζ2 ((kg·m²/s)²)
  double sigma = 0.0;     ///< σ on the orbit (kg·m²/s)
  double theta_dot = 0.0; ///< θ̇ = σ/I (rad/s)
  Eigen::Vector4d u = Eigen::Vector4d::Zero();  ///< joint torques, model::jointTorqueMap() joints 1..4 (N·m)
  model::Vec2 force = model::Vec2::Zero();      ///< ground reaction on the stance foot (F_t, F_n) (N)
  model::Vec2 swing_foot = model::Vec2::Zero(); ///< swing-foot position (m)
};

struct HzdAnalysis {
  // ---- restricted Poincaré map ---------------------------------------------
  double delta_zero = 0.0, delta_sq_zero = 0.0;
  double v_zero_minus = 0.0;         ///< V_zero(θ⁻), (kg·m²/s)²
  double v_zero_minus_error = 0.0;   ///< |V_zero(θ⁻; N panels) − V_zero(θ⁻; N/2)|
  double v_max = 0.0, theta_v_max = 0.0;
  double zeta2_minus_star = 0.0;     ///< ζ2⁻* (NaN when no fixed point)
  double zeta2_plus_star = 0.0;      ///< ζ2⁺* = δ² ζ2⁻*
  double sigma_plus_star = 0.0, sigma_minus_star = 0.0;  ///< √(2ζ2±*), our sign
  bool exists = false;               ///< ζ2⁻* > 0 and ζ2⁺* > V_max
  bool stable = false;               ///< 0 < δ² < 1
  double stability_margin = 0.0;     ///< ζ2⁺* − V_max = −(δ²/(1−δ²)V⁻ + V_max)
  double domain_lo = 0.0, domain_hi = 0.0;  ///< ζ2⁻ interval of the map (step completes, no slip, Fn > 0)
  double friction_lo = 0.0;  ///< the lower end from friction and Fn > 0 alone (−inf when unbounded)
  bool star_in_domain = false;
  /// The same map in the variables of gait/poincare.h (η = 2ζ2⁻), for iterateMap().
  PoincareMap map;
  // ---- the orbit ------------------------------------------------------------
  double min_inertia = 0.0;     ///< min I(θ)·sign(θ⁻ − θ⁺): > 0 is the phase advancing
  double theta_dot_plus = 0.0, theta_dot_minus = 0.0;
  double step_time = 0.0;       ///< s
  double step_length = 0.0;     ///< swing-foot x at θ⁻ (m)
  double torque_sq_integral = 0.0;  ///< ∫ Σ u_j² dt over a step (N²·m²·s)
  double cost = 0.0;            ///< torque_sq_integral / step_length (N²·m·s)
  double max_abs_torque = 0.0;  ///< N·m
  double min_normal_force = 0.0, max_normal_force = 0.0, max_friction_ratio = 0.0;
  double impact_friction_ratio = 0.0;
  double liftoff_velocity = 0.0;  ///< old stance foot's vertical velocity after impact (m/s), > 0
  double min_interior_clearance = 0.0, peak_clearance = 0.0;
  double min_knee_flexion = 0.0, max_knee_flexion = 0.0;
  /// Hybrid invariance residuals of the gait as written: |s(q⁺)| and
  /// ‖y(q⁺)‖∞, ‖ẏ(q⁺, q̇⁺)‖∞ per unit θ̇⁻ (gait/hzd/hzd_invariance.h).
  double invariance_residual = 0.0;
  std::vector<HzdSample> samples;
};

/// Never throws for a bad gait (undefined quantities are NaN); throws
/// std::invalid_argument for bad options.
HzdAnalysis analyzeHzdGait(const model::FiveLinkModel& model, const HzdGait& gait, model::Leg stance,
                           const HzdAnalysisOptions& options = {});

/// One line per failed condition: 0 < δ² < 1, a fixed point with ζ2⁺* > V_max
/// inside the domain, the phase advancing, no slip (single support and impact),
/// Fn > 0, lift-off, interior clearance, knees in (0, π), invariance to 1e-6.
std::vector<std::string> hzdFailures(const HzdAnalysis& a, double mu);

}  // namespace fivelink::gait
