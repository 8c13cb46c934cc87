#pragma once
/// Pinned-base five-link chain: kinematics and the closed-form dynamics of
/// seed 000 Appendix (A1)–(A3), in absolute angles, stance foot at the origin.
///
///   D(θ) θ̈ + C(θ,θ̇) θ̇ + G(θ) = τ_gen      θ ∈ R⁵ (rad), D 5×5 (kg·m²)
///   D_ij = p_ij cos(θ_i − θ_j)                                   (A1)
///   [C(θ,θ̇) θ̇]_i = Σ_j p_ij sin(θ_i − θ_j) θ̇_j²                 (A2)
///   G_i = −g_i sin θ_i   (sign derived: V = Σ g_i cos θ_i, G = ∂V/∂θ;
///                         the Appendix prints +; docs/conventions.md
///                         "Gravity sign of (A3)")  (A3)
/// τ_gen is the generalised force conjugate to the absolute angles. A joint
/// torque τ_j acting between parent link a and child link b enters as
/// +τ_j on b and −τ_j on a (see jointTorqueMap()).
#include "model/params.h"
#include "model/types.h"

namespace fivelink::model {

/// Every position is relative to the chain base foot, in metres, (x, y).
struct ChainKinematics {
  Vec2 knee_stance, hip, torso_top, knee_swing, foot_swing;
  std::array<Vec2, 5> com;  ///< link COMs, chain order
  Vec2 com_total;
};

class ChainModel {
 public:
  explicit ChainModel(const ChainParams& params);

  const ChainParams& params() const { return params_; }
  double totalMass() const { return m_total_; }
  /// p_ij of (A1) and g_i of (A3), precomputed.
  const Mat5& p() const { return p_; }
  const Vec5& g() const { return g_; }
  /// c_i = g_i / gravity: first mass moment of the subtree hanging on link i
  /// about its proximal joint (kg·m). Σ m_k r_k = Σ c_i (sin θ_i, cos θ_i).
  const Vec5& c() const { return c_; }

  // ---- kinematics --------------------------------------------------------
  ChainKinematics kinematics(const Vec5& theta) const;
  Vec2 hip(const Vec5& theta) const;
  Vec2 swingFoot(const Vec5& theta) const;
  /// J (2×5) with ṗ_swingfoot = J θ̇, and J̇θ̇ (2).
  Mat25 swingFootJacobian(const Vec5& theta) const;
  Vec2 swingFootJdotQdot(const Vec5& theta, const Vec5& dtheta) const;
  /// Total COM r_G (m), its Jacobian (2×5), and its acceleration bias J̇_G θ̇.
  Vec2 com(const Vec5& theta) const;
  Mat25 comJacobian(const Vec5& theta) const;
  Vec2 comJdotQdot(const Vec5& theta, const Vec5& dtheta) const;

  // ---- dynamics (seed 000 Appendix) -----------------------------------------
  Mat5 massMatrix(const Vec5& theta) const;                       // D, (A1)
  Vec5 coriolis(const Vec5& theta, const Vec5& dtheta) const;     // C θ̇, (A2)
  Vec5 gravityVector(const Vec5& theta) const;                    // G, (A3)
  /// Coriolis matrix C(θ,θ̇) with C θ̇ = coriolis(), C_ij = p_ij sin(θi−θj) θ̇j.
  Mat5 coriolisMatrix(const Vec5& theta, const Vec5& dtheta) const;
  /// θ̈ = D⁻¹(τ_gen − Cθ̇ − G) for a pinned base.
  Vec5 forwardDynamics(const Vec5& theta, const Vec5& dtheta, const Vec5& tau_gen) const;

  double kineticEnergy(const Vec5& theta, const Vec5& dtheta) const;
  /// Potential energy (J) relative to the base foot's height: Σ g_i cos θ_i.
  double potentialEnergy(const Vec5& theta) const;
  /// ζ = B⊥ D θ̇ with B⊥ = [1 1 1 1 1] (seed 002 eq. 7–9): angular momentum
  /// about the pinned base foot, kg·m²/s, positive for forward (clockwise in
  /// the x-forward/y-up view) rotation. The seed's sign is the opposite.
  double zeta(const Vec5& theta, const Vec5& dtheta) const;

 private:
  ChainParams params_;
  Mat5 p_;
  Vec5 g_, c_;
  double m_total_;
};

/// Joint torques → generalised forces on absolute angles: τ_gen = S τ_joint.
/// Joint torques use the engine's (MJCF) convention: every hinge is about +y
/// (which turns +z toward +x, the same sense as θ), its angle is child minus
/// parent in the tree rooted at the torso, and the thigh/shank hinge angles
/// are zero with the leg hanging straight down. Joint order:
///   0 stance ankle (foot is the child of the shank; the foot is held by the
///     ground, so +τ acts on link 1 as −τ),
///   1 stance knee   q = θ1 − θ2,
///   2 stance hip    q = θ2 − θ3,
///   3 swing hip     q = θ4 − θ3 − π,
///   4 swing knee    q = θ5 − θ4.
/// Columns 1–4 sum to zero (internal torques), so B⊥ S e_j = 0 for them.
Mat5 jointTorqueMap();

}  // namespace fivelink::model
