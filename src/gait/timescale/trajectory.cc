#include "gait/timescale/trajectory.h"

#include <cmath>

#include <Eigen/LU>

namespace fivelink::gait {

TrajectoryPoint TimeScaleTrajectory::eval(double s) const {
  // Horner for q and its two s-derivatives.
  TrajectoryPoint p;
  p.q = a_.col(5);
  p.dq = 5.0 * a_.col(5);
  p.ddq = 20.0 * a_.col(5);
  for (int k = 4; k >= 0; --k) {
    p.q = p.q * s + a_.col(k);
    if (k >= 1) p.dq = p.dq * s + static_cast<double>(k) * a_.col(k);
    if (k >= 2) p.ddq = p.ddq * s + static_cast<double>(k * (k - 1)) * a_.col(k);
  }
  return p;
}

TimeScaleTrajectory TimeScaleTrajectory::fromKnots(const Vec5& q0, const Vec5& qm,
                                                   const Vec5& q1, const Vec5& dq0,
                                                   const Vec5& dqm, const Vec5& dq1) {
  // Rows: value or slope conditions at s = 0, 1/2, 1; columns: powers 0..5.
  static const Eigen::Matrix<double, 6, 6> kInverse = [] {
    Eigen::Matrix<double, 6, 6> V = Eigen::Matrix<double, 6, 6>::Zero();
    const double knots[3] = {0.0, 0.5, 1.0};
    for (int r = 0; r < 3; ++r) {
      const double s = knots[r];
      for (int k = 0; k < 6; ++k) {
        V(2 * r, k) = std::pow(s, k);
        V(2 * r + 1, k) = k == 0 ? 0.0 : k * std::pow(s, k - 1);
      }
    }
    return Eigen::Matrix<double, 6, 6>(V.inverse());
  }();
  Coeffs a;
  for (int i = 0; i < 5; ++i) {
    Eigen::Matrix<double, 6, 1> rhs;
    rhs << q0(i), dq0(i), qm(i), dqm(i), q1(i), dq1(i);
    a.row(i) = (kInverse * rhs).transpose();
  }
  return TimeScaleTrajectory(a);
}

}  // namespace fivelink::gait
