#pragma once
/// The robot constrained to a time-scale gait q = q_d(s): seed 002 §3.1.
/// All quantities are for the chain rooted at `stance` of the analytic model,
/// in the project's absolute angles (rad), x forward / y up (m), stance foot
/// at the origin.
///
/// Sign of ζ: ζ = B⊥ D θ̇ with B⊥ = [1 1 1 1 1] is the angular momentum about
/// the stance foot, positive for forward (clockwise in the x-forward/y-up
/// view) rotation (model::ChainModel::zeta). The seed's ζ has the opposite
/// sign (its ζ0c = −8.01 for forward walking), and so do its φ1 and B⊥Mq';
/// ζ², φ2, Δζ, η and the Poincaré map are the same in both conventions.
#include "gait/timescale/trajectory.h"
#include "model/five_link_model.h"

namespace fivelink::gait {

using model::Vec2;

/// Geometry of the gait at one s: everything that does not depend on ṡ.
struct GaitGeometry {
  double s = 0.0;
  TrajectoryPoint traj;      ///< q_d, q_d', q_d''
  double phi1 = 0.0;         ///< φ1 = B⊥G(q) (N·m); ζ̇ = −φ1 (seed eq. 7, our sign)
  double bdq = 0.0;          ///< B⊥ D(q) q' (kg·m² per unit s); > 0 is eq. (14) in our sign
  double bcq = 0.0;          ///< B⊥ C(q, q') q' (kg·m² per unit s²)
  double bddq = 0.0;         ///< B⊥ D(q) q'' (kg·m² per unit s²)
  Vec2 swing_foot = Vec2::Zero();  ///< swing-foot position (m)
};

/// The gait's dynamic quantities at one s for a given ṡ² (eqs. 25–29, 33).
struct GaitPoint {
  double sdot_sq = 0.0;         ///< ṡ² (1/s²), eq. (26)
  double sddot = 0.0;           ///< s̈ (1/s²), eq. (27)
  Vec5 ddtheta = Vec5::Zero();  ///< θ̈ = q''ṡ² + q's̈ (rad/s²), eq. (25)
  Vec5 tau_gen = Vec5::Zero();  ///< generalised torques on absolute angles (N·m), eq. (33)
  Eigen::Vector4d u = Eigen::Vector4d::Zero();  ///< actuator torques (N·m), jointTorqueMap() joints 1..4
  Vec2 force = Vec2::Zero();    ///< ground reaction on the stance foot (F_t, F_n) (N), eqs. (23)–(29)
  double power_per_s = 0.0;     ///< q'ᵀ τ_gen (J per unit s), the integrand of eq. (32)
  double actuator_power_per_s = 0.0;  ///< Σ_j |ω'_j u_j| (J per unit s), ω' = Sᵀq'
};

class GaitDynamics {
 public:
  /// `model` must outlive this object.
  GaitDynamics(const model::FiveLinkModel& model, const TimeScaleTrajectory& traj,
               model::Leg stance = model::Leg::kLeft);

  const model::ChainModel& chain() const { return *chain_; }
  const TimeScaleTrajectory& trajectory() const { return traj_; }
  model::Leg stance() const { return stance_; }

  GaitGeometry geometry(double s) const;
  /// Quantities at s for a given ṡ²; s̈ from eq. (27), forces and torques
  /// from (23)–(29), (33). No allocation.
  GaitPoint point(const GaitGeometry& g, double sdot_sq) const;

  /// 2 φ1(q(s)) B⊥D(q(s)) q'(s), the integrand of φ2 (seed eq. 15).
  double phi2Integrand(double s) const;
  /// θ̇⁺ = E Δ(q(1)) q'(1): post-impact, relabelled rates per unit ṡ1 in the
  /// new stance chain (seed eqs. 4–5), from model::rigidImpact.
  Vec5 impactVelocityPerSdot() const;
  /// Δζ = ζ⁺/ζ⁻ for the gait (seed eq. 12): B⊥D(q⁺)EΔq'(1) / B⊥D(q(1))q'(1).
  double deltaZeta() const;

  /// Actuator torques u (jointTorqueMap() joints 1..4) from generalised
  /// torques with B⊥τ_gen = 0, and back: τ_gen = S[:,1:4] u.
  Eigen::Vector4d actuatorFromGeneralised(const Vec5& tau_gen) const;

 private:
  const model::FiveLinkModel* model_;
  const model::ChainModel* chain_;
  TimeScaleTrajectory traj_;
  model::Leg stance_;
  Eigen::Matrix<double, 5, 4> s14_;
  Eigen::Matrix<double, 4, 5> s14_pinv_;
};

}  // namespace fivelink::gait
