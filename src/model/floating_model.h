#pragma once
/// Floating 7-DOF five-link model (seed 002 §7): q = (x_b, y_b, θ1..θ5) with
/// (x_b, y_b) the world position of the chain base foot (m) and θ the absolute
/// angles (rad). No contact: the base is free.
///
///   M(q) q̈ + h(q, q̇) = Q          M 7×7, h = C(q,q̇)q̇ + g(q), Q 7 (N, N·m)
///   M = [ m_t I₂   A(θ) ]    A = [ c_i cos θ_i ; −c_i sin θ_i ]  (2×5)
///       [ A(θ)ᵀ    D(θ) ]
///   h = [ Ȧθ̇ + (0, m_t g) ;  C(θ,θ̇)θ̇ + G(θ) ]
/// (the cross terms ṗ_bᵀ A θ̇ contribute nothing to the angle rows).
#include "model/chain_model.h"

namespace fivelink::model {

class FloatingModel {
 public:
  explicit FloatingModel(const ChainModel& chain) : chain_(&chain) {}
  const ChainModel& chain() const { return *chain_; }

  Mat7 massMatrix(const Vec5& theta) const;
  Vec7 bias(const Vec5& theta, const Vec5& dtheta) const;  ///< h = C q̇ + g
  /// q̈ = M⁻¹(Q − h).
  Vec7 forwardDynamics(const FloatingState& s, const Vec7& Q) const;
  /// World Jacobian (2×7) of the swing foot: v_W_swing = J v.
  Mat27 swingFootJacobian(const Vec5& theta) const;
  /// World position / velocity of the swing foot, link COMs, total COM.
  Vec2 swingFootPosition(const FloatingState& s) const;
  Vec2 swingFootVelocity(const FloatingState& s) const;
  Vec2 comPosition(const FloatingState& s) const;
  Vec2 comVelocity(const FloatingState& s) const;
  /// Angular momentum (kg·m²/s) about world point p_W, positive clockwise
  /// (forward rotation), same sign as ChainModel::zeta. Uses link COM
  /// velocities including the base velocity, so it is exact for a moving base.
  double angularMomentumAbout(const FloatingState& s, const Vec2& p_W) const;
  double kineticEnergy(const FloatingState& s) const;
  /// m g y summed over links, with y measured in the world frame (J).
  double potentialEnergyWorld(const FloatingState& s) const;

 private:
  const ChainModel* chain_;
};

}  // namespace fivelink::model
