#include "controllers/dsp/dsp_joint_pd.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

#include "controllers/dsp/dsp_sliding_mode.h"

namespace fivelink::controllers {

void DspJointPdGains::validate() const {
  for (int i = 0; i < 5; ++i) {
    if (!std::isfinite(kp(i)) || kp(i) < 0.0 || kp(i) > 1e6) {
      throw std::invalid_argument(
          fmt::format("dsp_joint_pd: kp[{}] = {} N*m/rad is outside [0, 1e6]", i, kp(i)));
    }
    if (!std::isfinite(kd(i)) || kd(i) < 0.0 || kd(i) > 1e5) {
      throw std::invalid_argument(
          fmt::format("dsp_joint_pd: kd[{}] = {} N*m*s/rad is outside [0, 1e5]", i, kd(i)));
    }
  }
  load_sharing.validate();
}

DspJointPdController::DspJointPdController(const model::DspModel& estimated,
                                           const DspJointPdGains& gains)
    : model_(estimated), gains_(gains), S_(model::jointTorqueMap()), Sinv_(S_.inverse()) {
  gains_.validate();
}

const DspJointPdController::Feedforward& DspJointPdController::feedforward(
    const DspReferencePoint& r) const {
  if (ff_.valid && ff_.p == r.p && ff_.dp == r.dp && ff_.ddp == r.ddp) return ff_;
  ff_.p = r.p;
  ff_.dp = r.dp;
  ff_.ddp = r.ddp;
  ff_.th_d = model_.inverseKinematicsClamped(r.p);
  ff_.dth_d = model_.dthetaFromDp(ff_.th_d, r.dp);
  ff_.tau_ff = Vec5::Zero();
  if (gains_.feedforward) {
    const model::DspTerms ref = model_.terms(ff_.th_d, ff_.dth_d);
    ff_.tau_ff = Sinv_ * shareLoad(model_, ref, ff_.th_d, ff_.dth_d,
                                   equivalentControl(ref, r.dp, r.ddp), r.ddp, gains_.load_sharing);
  }
  ff_.valid = true;
  return ff_;
}

DspControlOutput DspJointPdController::compute(const DspMeasurement& m,
                                               const DspReferencePoint& r, double dt,
                                               DspControllerState& state) const {
  DspControlOutput out = trackingErrors(m, r);
  const Feedforward& ff = feedforward(r);
  const Vec5& th_d = ff.th_d;
  const Vec5& dth_d = ff.dth_d;
  Vec5 tau = ff.tau_ff;
  const Vec5 q_err = S_.transpose() * (th_d - m.theta);
  const Vec5 dq_err = S_.transpose() * (dth_d - m.dtheta);
  tau += gains_.kp.cwiseProduct(q_err) + gains_.kd.cwiseProduct(dq_err);
  out.tau_joint = tau;
  out.T = S_ * tau;
  state.integral_e += out.e * dt;  // diagnostics only
  return out;
}

}  // namespace fivelink::controllers
