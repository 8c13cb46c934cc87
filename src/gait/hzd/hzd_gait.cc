#include "gait/hzd/hzd_gait.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

namespace fivelink::gait {

HzdGait::HzdGait(double c0, const Vec5& c, double theta_plus, double theta_minus, const Vec4& h0,
                 const Mat45& H0, const BezierCoeffs& alpha)
    : c0_(c0), c_(c), theta_plus_(theta_plus), theta_minus_(theta_minus), h0_(h0), H0_(H0), alpha_(alpha) {
  if (!(std::isfinite(c0) && c.allFinite() && h0.allFinite() && H0.allFinite() && alpha.allFinite() &&
        std::isfinite(theta_plus) && std::isfinite(theta_minus)))
    throw std::invalid_argument("hzd gait: every number must be finite");
  if (!(std::abs(theta_minus - theta_plus) >= 1e-3))
    throw std::invalid_argument(fmt::format(
        "hzd gait: |theta_minus - theta_plus| = {} rad must be >= 1e-3", std::abs(theta_minus - theta_plus)));
  if (alpha.cols() < 4)
    throw std::invalid_argument(fmt::format("hzd gait: Bezier degree {} is outside [3, 20]", alpha.cols() - 1));
  model::Mat5 H;
  H.topRows<4>() = H0;
  H.row(4) = c.transpose();
  const Eigen::FullPivLU<model::Mat5> lu(H);
  if (!lu.isInvertible() || lu.rcond() < 1e-8)
    throw std::invalid_argument(fmt::format(
        "hzd gait: [H0; c] is singular (reciprocal condition {:.3g}, must be >= 1e-8)", lu.rcond()));
  Hinv_ = lu.inverse();
}

Vec4 HzdGait::output(const Vec5& q) const {
  return h0_ + H0_ * q - desired(phaseOf(phase(q))).h;
}

Vec4 HzdGait::outputRate(const Vec5& q, const Vec5& dq) const {
  const BezierPoint d = desired(phaseOf(phase(q)));
  return H0_ * dq - d.dh * (c_.dot(dq) / thetaSpan());
}

TrajectoryPoint HzdGait::manifold(double theta) const {
  const double span = thetaSpan();
  const BezierPoint d = desired(phaseOf(theta));
  Vec5 rhs;
  rhs << d.h - h0_, theta - c0_;
  TrajectoryPoint p;
  p.q = Hinv_ * rhs;
  rhs << d.dh / span, 1.0;
  p.dq = Hinv_ * rhs;
  rhs << d.ddh / (span * span), 0.0;
  p.ddq = Hinv_ * rhs;
  return p;
}

HzdCoordinates jointAngleCoordinates() {
  HzdCoordinates k;
  k.H0 << 1, -1, 0, 0, 0,   //
      0, 1, -1, 0, 0,       //
      0, 0, -1, 1, 0,       //
      0, 0, 0, -1, 1;
  k.h0 << 0.0, 0.0, -M_PI, 0.0;
  k.c << 0.5, 0.5, 0.0, 0.0, 0.0;
  k.c0 = 0.0;
  return k;
}

}  // namespace fivelink::gait
