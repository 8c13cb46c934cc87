#include "controllers/dsp_controller.h"

#include <Eigen/LU>

namespace fivelink::controllers {

void DspController::reset(const DspMeasurement&, const DspReferencePoint&,
                          DspControllerState& state) const {
  state.integral_e.setZero();
}

Vec5 jointTorquesFromGeneralised(const Vec5& T) {
  static const Mat5 kSinv = model::jointTorqueMap().inverse();
  return kSinv * T;
}

model::Mat53 pseudoInverse(const model::Mat35& C) {
  const model::Mat3 CCt = C * C.transpose();
  return C.transpose() * CCt.inverse();
}

}  // namespace fivelink::controllers
