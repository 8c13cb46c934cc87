#include "model/impact.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace fivelink::model {

Mat5 relabelMatrix() {
  Mat5 E = Mat5::Zero();
  for (int i = 0; i < 5; ++i) E(i, 4 - i) = 1.0;
  return E;
}

Vec5 relabelOffset() {
  Vec5 d;
  d << -M_PI, -M_PI, 0.0, M_PI, M_PI;
  return d;
}

// Seed 002 eq. (6): θ⁺ = E θ⁻ + d, θ̇⁺ = E θ̇⁻; the new base foot is the old
// swing foot, whose world position and velocity carry over.
FloatingState relabel(const FloatingState& s, const FiveLinkModel& model) {
  const FloatingModel& pre = model.floating(s.stance);
  FloatingState out;
  out.stance = other(s.stance);
  out.p_W_base = pre.swingFootPosition(s);
  out.v_W_base = pre.swingFootVelocity(s);
  const Mat5 E = relabelMatrix();
  out.theta = E * s.theta + relabelOffset();
  out.dtheta = E * s.dtheta;
  return out;
}

// Seed 002 §2.2 (H1–H3) as a KKT solve on the floating model:
//   [ M   −Jᵀ ] [q̇⁺]   [M q̇⁻]
//   [ J    0  ] [ Λ ] = [ 0  ]
ImpactResult rigidImpact(const FloatingState& pre, const FiveLinkModel& model) {
  const FloatingModel& fm = model.floating(pre.stance);
  const Mat7 M = fm.massMatrix(pre.theta);
  const Mat27 J = fm.swingFootJacobian(pre.theta);
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  K.topLeftCorner<7, 7>() = M;
  K.topRightCorner<7, 2>() = -J.transpose();
  K.bottomLeftCorner<2, 7>() = J;
  Eigen::Matrix<double, 9, 1> rhs = Eigen::Matrix<double, 9, 1>::Zero();
  rhs.head<7>() = M * pre.v();
  const Eigen::Matrix<double, 9, 1> sol = K.partialPivLu().solve(rhs);
  FloatingState post_unlabelled = pre;
  post_unlabelled.setV(sol.head<7>());
  ImpactResult result;
  result.impulse = sol.tail<2>();
  result.post = relabel(post_unlabelled, model);
  return result;
}

}  // namespace fivelink::model
