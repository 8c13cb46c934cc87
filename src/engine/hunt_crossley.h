#pragma once
/// Seed 002's elastic ground, as a pure per-contact-point law (no MuJoCo here):
/// Hunt-Crossley normal force (seed 002 eq. 41) and LuGre friction (eq. 42),
/// Table 3 parameters. The MuJoCo applicator is engine/hunt_crossley_ground.h.
///
/// Notation (seed 002, per contact point, in the contact frame):
///   y   gap along the surface normal n, m (y < 0: penetration)
///   ẏ   gap rate, m/s (ẏ < 0: moving into the ground)
///   ẋ   slip velocity of the contact point along the tangent t, m/s
///   ρ   LuGre bristle deflection, m
/// Hunt-Crossley:  F_n = k_v |y|^n − δ_v |y|^n ẏ   for y < 0, else 0,
///                 clamped at F_n >= 0 (no adhesion on fast rebound).
/// LuGre:          F_t = (α1 ρ + α2 ρ̇ + α3 ẋ) F_n,  ρ̇ = ẋ − (α1/β) |ẋ| ρ.
/// F_t has the sign of ẋ (it is the resistance); the force ON the foot along t
/// is −F_t. In steady sliding ρ → (β/α1) sign(ẋ), ρ̇ → 0, so
/// F_t → (β + α3 |ẋ|) F_n sign(ẋ): β is the Coulomb coefficient.
/// At rest under a tangential load L (|L| < β F_n) the bristles act as a spring
/// of stiffness α1 F_n (38 kN/m at 15 kg): deflection ρ = L / (α1 F_n), no creep.

namespace fivelink::engine {

/// Seed 002 Table 3. Units as given; all finite.
struct HuntCrossleyParams {
  double k_v = 8.9e5;      ///< normal stiffness, N/m^n, > 0
  double delta_v = 4.6e3;  ///< normal damping, N·s/m^(n+1), >= 0
  double n = 1.5;          ///< exponent, in [1, 3]
  double alpha1 = 260.0;   ///< bristle stiffness (normalised), 1/m, > 0
  double alpha2 = 0.6;     ///< bristle damping (normalised), s/m, >= 0
  double alpha3 = 0.018;   ///< viscous friction (normalised), s/m, >= 0
  double beta = 0.5;       ///< Coulomb coefficient, in (0, 5]
  /// Throws std::invalid_argument "hunt_crossley: <key> = <v> outside <range>".
  void validate() const;
};

/// LuGre internal state of one contact point (seed 002 eq. 42).
struct LuGreState {
  double rho = 0.0;  ///< bristle deflection along the tangent, m
};

/// Forces of one contact point over one step, contact frame (n, t).
struct HuntCrossleyForce {
  double normal = 0.0;      ///< F_n >= 0, N: force ON the foot along +n
  double tangential = 0.0;  ///< −F_t, N: force ON the foot along +t (opposes ẋ)
  double rho_mean = 0.0;    ///< mean bristle deflection ρ̄ over the step, m
  double rho_dot = 0.0;     ///< mean bristle rate (ρ(t+dt) − ρ(t))/dt, m/s
};

/// Seed 002 eq. 41: F_n (N) from gap y (m) and gap rate ẏ (m/s); 0 for y >= 0,
/// clamped at >= 0.
double huntCrossleyNormal(const HuntCrossleyParams& p, double gap, double gap_rate);

/// Exact solution of the LuGre bristle ODE (seed 002 eq. 42) over dt with ẋ
/// held constant: ρ̇ = ẋ − c ρ is linear in ρ with c = (α1/β)|ẋ| >= 0, so
///   ρ(t+dt) = ρ e^{−c dt} + ẋ dt · φ(c dt),   φ(h) = (1 − e^{−h})/h  (φ(0) = 1),
/// and its mean over the step is
///   ρ̄ = ρ_ss + (ρ − ρ_ss) φ(c dt),  ρ_ss = ẋ / c = (β/α1) sign(ẋ)
///   (for c dt → 0: ρ̄ = ρ + ẋ dt / 2).
/// Unconditionally stable (e^{−h} ∈ (0, 1]; ρ moves monotonically toward ρ_ss
/// and never overshoots it), whereas explicit Euler overshoots for c dt > 1
/// and diverges for c dt > 2, i.e. |ẋ| > 7.7 m/s at dt = 0.5 ms
/// (c = 520·|ẋ| 1/s with Table 3: 520/s at 1 m/s).
/// Returns ρ(t+dt); writes ρ̄ to *rho_mean if not null. dt > 0 (s).
double lugreAdvance(const HuntCrossleyParams& p, double rho, double slip_velocity, double dt,
                    double* rho_mean = nullptr);

/// One step of the contact law for one point (seed 002 eqs. 41-42), with F_n
/// and ẋ held over [t, t+dt] (zero-order hold, the way the force is applied
/// to MuJoCo): returns F_n and the step-mean friction
///   F_t = (α1 ρ̄ + α2 (ρ(t+dt) − ρ(t))/dt + α3 ẋ) F_n,
/// i.e. the exact mean of eq. 42 over the step for frozen ẋ and F_n, and
/// advances state->rho to ρ(t+dt). Out of contact (y >= 0) the bristles are
/// unloaded: ρ is reset to 0 and both forces are 0 (the seed does not say;
/// this keeps a swing foot's velocity from pre-loading the next stance).
/// dt > 0 (s); inputs finite (std::invalid_argument otherwise).
HuntCrossleyForce huntCrossleyLuGre(const HuntCrossleyParams& p, double gap, double gap_rate,
                                    double slip_velocity, double dt, LuGreState* state);

/// Static penetration (m) under a normal load f (N): |y| = (f / k_v)^(1/n).
double huntCrossleyStaticPenetration(const HuntCrossleyParams& p, double load);

}  // namespace fivelink::engine
