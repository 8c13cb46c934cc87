#include "gait/hzd/hzd_fit.h"

#include <stdexcept>

#include <Eigen/QR>
#include <fmt/format.h>

#include "gait/hzd/hzd_invariance.h"

namespace fivelink::gait {

HzdGait fitHzdToTimeScale(const model::FiveLinkModel& model, const TimeScaleTrajectory& traj, model::Leg stance,
                          int degree, const HzdCoordinates& k) {
  if (!(degree >= 4 && degree <= 20))
    throw std::invalid_argument(fmt::format("hzd fit: degree {} is outside [4, 20]", degree));
  constexpr int kSamples = 200;
  // The phase must be strictly monotone along the time-scale gait.
  double sign = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double rate = k.c.dot(traj.dq(static_cast<double>(i) / kSamples));
    if (i == 0) sign = rate > 0.0 ? 1.0 : -1.0;
    if (!(rate * sign > 0.0))
      throw std::invalid_argument(fmt::format(
          "hzd fit: the phase c.q is not strictly monotone along the gait (c.q' = {} at s = {})", rate,
          static_cast<double>(i) / kSamples));
  }
  const TrajectoryPoint end = traj.eval(1.0);
  const double theta_minus = k.c0 + k.c.dot(end.q);
  BezierCoeffs alpha = BezierCoeffs::Zero(4, degree + 1);
  alpha.col(degree) = k.h0 + k.H0 * end.q;
  // A provisional θ⁺ (the time-scale gait's) for the slope; closeHybridInvariance sets the exact one.
  const double theta_plus0 = k.c0 + k.c.dot(traj.q(0.0));
  const Vec4 dy_dtheta_end = k.H0 * end.dq / k.c.dot(end.dq);
  HzdGait g(k.c0, k.c, theta_plus0, theta_minus, k.h0, k.H0, alpha);
  g = closeHybridInvariance(model, g, stance);  // θ⁺ from α_M
  alpha.col(degree - 1) = alpha.col(degree) - (g.thetaSpan() / degree) * dy_dtheta_end;
  g.setAlpha(alpha);
  g = closeHybridInvariance(model, g, stance);  // α_0, α_1 with the final α_{M−1}
  alpha = g.alpha();
  // Least squares for α_2 .. α_{M−2} (the same basis for the four outputs).
  const int free = degree - 3;
  Eigen::MatrixXd A(kSamples + 1, free);
  Eigen::MatrixXd b(kSamples + 1, 4);
  for (int i = 0; i <= kSamples; ++i) {
    const Vec5 q = traj.q(static_cast<double>(i) / kSamples);
    const double s = g.phaseOf(g.phase(q));
    Vec4 rhs = k.h0 + k.H0 * q;
    for (int j : {0, 1, degree - 1, degree}) rhs -= alpha.col(j) * bernstein(degree, j, s);
    for (int j = 0; j < free; ++j) A(i, j) = bernstein(degree, j + 2, s);
    b.row(i) = rhs.transpose();
  }
  const Eigen::MatrixXd x = A.colPivHouseholderQr().solve(b);
  for (int j = 0; j < free; ++j) alpha.col(j + 2) = x.row(j).transpose();
  g.setAlpha(alpha);
  return g;
}

}  // namespace fivelink::gait
