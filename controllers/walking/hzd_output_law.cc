#include "controllers/walking/hzd_output_law.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

namespace fivelink::controllers {

HzdOutputLaw::HzdOutputLaw(const model::FiveLinkModel& believed, const gait::HzdGait& gait, HzdGains gains,
                           double torque_limit)
    : model_(believed), gait_(gait), gains_(gains), torque_limit_(torque_limit),
      s14_(model::jointTorqueMap().rightCols<4>()) {
  auto in = [](double v, double hi) { return std::isfinite(v) && v > 0.0 && v <= hi; };
  if (!in(gains.kp, 1e3) || !in(gains.kd, 1e3) || !in(gains.epsilon, 1.0))
    throw std::invalid_argument(fmt::format(
        "hzd law: kp = {}, kd = {} must be in (0, 1e3] and epsilon = {} s in (0, 1]", gains.kp, gains.kd,
        gains.epsilon));
  if (!(torque_limit > 0.0))
    throw std::invalid_argument(fmt::format("hzd law: torque limit {} N m must be > 0", torque_limit));
}

HzdCommand HzdOutputLaw::step(const model::ChainState& x, model::Leg stance) const {
  const model::ChainModel& chain = model_.chain(stance);
  const gait::HzdGait& g = gait_;
  const double span = g.thetaSpan();
  HzdCommand out;
  out.s = g.phaseOf(g.phase(x.theta));
  const gait::BezierPoint d = g.desired(out.s);
  const double theta_dot = g.c().dot(x.dtheta);
  const Eigen::Matrix<double, 4, 5> J = g.H0() - (d.dh / span) * g.c().transpose();
  out.y = g.h0() + g.H0() * x.theta - d.h;
  out.dy = J * x.dtheta;
  const model::Mat5 D = chain.massMatrix(x.theta);
  const model::Vec5 h = chain.coriolis(x.theta, x.dtheta) + chain.gravityVector(x.theta);
  const Eigen::LDLT<model::Mat5> ldlt(D);
  const Eigen::Matrix<double, 5, 4> dinv_s = ldlt.solve(s14_);
  const Eigen::Matrix4d lglf = J * dinv_s;
  const gait::Vec4 lf2 = -J * ldlt.solve(h) - d.ddh * (theta_dot * theta_dot / (span * span));
  const double eps = gains_.epsilon;
  const gait::Vec4 v = -gains_.kp / (eps * eps) * out.y - gains_.kd / eps * out.dy;
  Eigen::Vector4d u = lglf.partialPivLu().solve(v - lf2);
  for (int j = 0; j < 4; ++j) {
    if (std::abs(u(j)) > torque_limit_) {
      u(j) = std::copysign(torque_limit_, u(j));
      out.saturated = true;
    }
  }
  out.tau_joint(0) = 0.0;
  out.tau_joint.tail<4>() = u;
  return out;
}

}  // namespace fivelink::controllers
