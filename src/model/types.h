#pragma once
/// Fixed-size Eigen types and state structs shared by every layer.
///
/// Angle convention (docs/conventions.md "Angles, frames and signs", the one
/// convention of the code base):
/// θ_i is the absolute angle of link i from the upward vertical through its
/// chain-proximal joint, positive when the distal end moves toward +x, so the
/// distal end of link i sits at l_i·(sin θ_i, cos θ_i) from its proximal end
/// (x forward, y up). Chain: 1 stance shank, 2 stance thigh, 3 torso,
/// 4 swing thigh, 5 swing shank (links 4, 5 hang from the hip, θ4, θ5 ≈ π).
#include <Eigen/Core>

namespace fivelink::model {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat2 = Eigen::Matrix<double, 2, 2>;
using Mat25 = Eigen::Matrix<double, 2, 5>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Mat27 = Eigen::Matrix<double, 2, 7>;

/// Which physical leg is the chain base (stance / leading leg): 0 or 1.
/// Leg 0 is "left" (MJCF prefix `l_`), leg 1 is "right" (`r_`).
enum class Leg : int { kLeft = 0, kRight = 1 };
inline Leg other(Leg leg) { return leg == Leg::kLeft ? Leg::kRight : Leg::kLeft; }

/// Pinned-base state: stance foot fixed at p_W_base (m), angles θ (rad) and
/// rates θ̇ (rad/s) in the absolute convention above.
struct ChainState {
  Vec5 theta = Vec5::Zero();
  Vec5 dtheta = Vec5::Zero();
};

/// Floating 7-DOF state (seed 002 §7): q = (x_b, y_b, θ1..θ5), where (x_b, y_b)
/// is the world position (m) of the chain base foot (the tip of link 1).
struct FloatingState {
  Leg stance = Leg::kLeft;          ///< physical leg whose foot is the chain base
  Vec2 p_W_base = Vec2::Zero();     ///< base-foot position in world, m
  Vec2 v_W_base = Vec2::Zero();     ///< base-foot velocity in world, m/s
  Vec5 theta = Vec5::Zero();        ///< absolute link angles, rad
  Vec5 dtheta = Vec5::Zero();       ///< absolute link rates, rad/s

  Vec7 q() const { Vec7 out; out << p_W_base, theta; return out; }
  Vec7 v() const { Vec7 out; out << v_W_base, dtheta; return out; }
  void setQ(const Vec7& q) { p_W_base = q.head<2>(); theta = q.tail<5>(); }
  void setV(const Vec7& v) { v_W_base = v.head<2>(); dtheta = v.tail<5>(); }
};

}  // namespace fivelink::model
