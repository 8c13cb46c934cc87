#include "controllers/baseline/baseline_controllers.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/QR>

namespace fivelink::controllers {

PostureComputedTorque::PostureComputedTorque(const model::FiveLinkModel& believed, model::Leg stance,
                                             const model::Vec5& theta_desired, PostureGains gains,
                                             bool actuated_ankle)
    : model_(believed), stance_(stance), theta_d_(theta_desired), gains_(gains),
      actuated_ankle_(actuated_ankle) {
  if (!(gains.kp > 0 && gains.kp <= 1e6 && gains.kd >= 0 && gains.kd <= 1e4))
    throw std::invalid_argument("posture_ct: kp must be in (0, 1e6] 1/s^2 and kd in [0, 1e4] 1/s");
  const model::Mat5 S = model::jointTorqueMap();
  S_inv_ = S.inverse();
  const Eigen::Matrix<double, 5, 4> S_int = S.rightCols<4>();
  internal_pinv_ = S_int.completeOrthogonalDecomposition().pseudoInverse();
}

void PostureComputedTorque::reset(const Observation&) {}

void PostureComputedTorque::compute(const Observation& obs, double, model::Vec5& tau_joint) {
  const model::ChainModel& ch = model_.chain(stance_);
  const model::Vec5& th = obs.state.theta;
  const model::Vec5& dth = obs.state.dtheta;
  error_ = theta_d_ - th;
  const model::Vec5 a = gains_.kp * error_ - gains_.kd * dth;
  const model::Vec5 tau_gen = ch.massMatrix(th) * a + ch.coriolis(th, dth) + ch.gravityVector(th);
  if (actuated_ankle_) {
    tau_joint = S_inv_ * tau_gen;
  } else {
    tau_joint(0) = 0.0;
    tau_joint.tail<4>() = internal_pinv_ * tau_gen;
  }
}

std::vector<SignalInfo> PostureComputedTorque::signals() const {
  std::vector<SignalInfo> out;
  for (int i = 1; i <= 5; ++i)
    out.push_back({"err_theta" + std::to_string(i), "rad", "tracking_error",
                   "theta_d - theta of link " + std::to_string(i), i, "", "", ""});
  return out;
}

void PostureComputedTorque::signalValues(double* out) const {
  for (int i = 0; i < 5; ++i) out[i] = error_(i);
}

}  // namespace fivelink::controllers
