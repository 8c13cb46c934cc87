#include "controllers/dsp/dsp_controller.h"

#include <Eigen/LU>

namespace fivelink::controllers {

void DspController::reset(const DspMeasurement&, const DspReferencePoint&,
                          DspControllerState& state) const {
  state.integral_e.setZero();
}

DspMeasurement measureDsp(const model::FloatingState& s, const model::DspModel& geometry) {
  DspMeasurement m;
  m.theta = s.theta;
  m.dtheta = s.dtheta;
  m.p = geometry.p(s.theta);
  m.dp = geometry.R(s.theta) * s.dtheta;
  return m;
}

Vec5 jointTorquesFromGeneralised(const Vec5& T) {
  static const Mat5 kSinv = model::jointTorqueMap().inverse();
  return kSinv * T;
}

DspControlOutput trackingErrors(const DspMeasurement& m, const DspReferencePoint& r) {
  DspControlOutput out;
  out.e = m.p - r.p;
  out.de = m.dp - r.dp;
  return out;
}

void finishStep(DspControlOutput& out, double dt, DspControllerState& state) {
  out.tau_joint = jointTorquesFromGeneralised(out.T);
  state.integral_e += out.e * dt;
}

model::Mat53 pseudoInverse(const model::Mat35& C) {
  const model::Mat3 CCt = C * C.transpose();
  return C.transpose() * CCt.inverse();
}

}  // namespace fivelink::controllers
