#include "controllers/walking/time_scale_tracker.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

namespace fivelink::controllers {

TimeScaleTracker::TimeScaleTracker(const model::FiveLinkModel& believed,
                                   const gait::TimeScaleTrajectory& gait, TimeScaleGains gains,
                                   PastEnd past_end)
    : model_(believed), gait_(gait), gains_(gains), past_end_(past_end) {
  if (!(std::isfinite(gains.kv) && gains.kv > 0.0 && std::isfinite(gains.kp) && gains.kp > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "time-scale tracker: gains kv = {}, kp = {} must be finite and > 0", gains.kv, gains.kp));
  }
  const Eigen::Matrix<double, 5, 4> s14 = model::jointTorqueMap().rightCols<4>();
  s14_pinv_ = (s14.transpose() * s14).inverse() * s14.transpose();
}

TimeScaleCommand TimeScaleTracker::step(const model::ChainState& x, model::Leg stance,
                                        const TimeScaleState& cs) const {
  const model::ChainModel& chain = model_.chain(stance);
  const gait::TrajectoryPoint d = desired(cs.s);
  TimeScaleCommand out;
  out.error = d.q - x.theta;
  const model::Vec5 de = d.dq * cs.sdot - x.dtheta;
  const model::Vec5 a0 = d.ddq * (cs.sdot * cs.sdot) + gains_.kv * de + gains_.kp * out.error;
  const model::Mat5 D = chain.massMatrix(x.theta);
  const model::Vec5 h = chain.coriolis(x.theta, x.dtheta) + chain.gravityVector(x.theta);
  out.sddot = -(D * a0 + h).sum() / (D * d.dq).sum();
  const model::Vec5 tau_gen = D * (a0 + d.dq * out.sddot) + h;
  out.tau_joint(0) = 0.0;
  out.tau_joint.tail<4>() = s14_pinv_ * tau_gen;
  return out;
}

TimeScaleState TimeScaleTracker::resetAtImpact(const model::ChainState& post,
                                               model::Leg new_stance) const {
  const model::ChainModel& chain = model_.chain(new_stance);
  const gait::TrajectoryPoint d = gait_.eval(0.0);
  TimeScaleState cs;
  cs.s = 0.0;
  cs.sdot = chain.zeta(post.theta, post.dtheta) / (chain.massMatrix(d.q) * d.dq).sum();
  return cs;
}

model::ChainState TimeScaleTracker::desiredState(const TimeScaleState& cs) const {
  const gait::TrajectoryPoint d = desired(cs.s);
  return {d.q, d.dq * cs.sdot};
}

gait::TrajectoryPoint TimeScaleTracker::desired(double s) const {
  if (s <= 1.0 || past_end_ == PastEnd::kQuintic) return gait_.eval(s);
  // Second-order Taylor continuation at s = 1: q_d, q_d', q_d'' stay
  // continuous there (no torque jump at a touchdown detected just past 1).
  gait::TrajectoryPoint end = gait_.eval(1.0);
  const double ds = s - 1.0;
  end.q += end.dq * ds + 0.5 * end.ddq * (ds * ds);
  end.dq += end.ddq * ds;
  return end;
}

void TimeScaleTracker::advance(TimeScaleState& cs, double sddot, double dt) {
  cs.sdot += sddot * dt;
  cs.s += cs.sdot * dt;
}

}  // namespace fivelink::controllers
