#include "controllers/dsp/dsp_harness_controller.h"

#include <algorithm>

#include "controllers/dsp/dsp_factory.h"

namespace fivelink::controllers {

DspHarnessController::DspHarnessController(const model::FiveLinkModel& believed, model::Leg leading,
                                           std::unique_ptr<gait::DspReference> reference,
                                           const std::string& kind, const DspControllerConfig& config)
    : believed_(believed), leading_(leading), reference_(std::move(reference)), kind_(kind),
      estimated_(believed_.chain(leading), reference_->footOffset()),
      controller_(makeDspController(kind, estimated_, config)) {}

namespace {
// Seed 000 §III assumption 2: the state is measured. p = (x_h, y_h, θ3) comes
// from the hip position sensor relative to the leading foot, not from the
// estimated link lengths (which are wrong under dimension mismatch).
DspMeasurement measure(const Observation& obs) {
  DspMeasurement m;
  m.theta = obs.state.theta;
  m.dtheta = obs.state.dtheta;
  const model::Vec2 rel = obs.p_W_hip - obs.state.p_W_base;
  const model::Vec2 vrel = obs.v_W_hip - obs.state.v_W_base;
  m.p = Vec3(rel.x(), rel.y(), obs.state.theta(2));
  m.dp = Vec3(vrel.x(), vrel.y(), obs.state.dtheta(2));
  return m;
}
}  // namespace

void DspHarnessController::reset(const Observation& obs) {
  const DspMeasurement m = measure(obs);
  controller_->reset(m, reference_->at(0.0), state_);
}

// One step of the chosen DSP law, then the estimated model's eq. (12b) ground
// forces at the measured state for the torques just computed.
void DspHarnessController::compute(const Observation& obs, double dt, model::Vec5& tau_joint) {
  const DspMeasurement m = measure(obs);
  const double t = std::min(obs.t, reference_->duration());
  last_ = controller_->compute(m, reference_->at(t), dt, state_);
  tau_joint = last_.tau_joint;
  const model::DspFootForces f = estimated_.footForces(m.theta, m.dtheta, last_.T);
  pred_lead_ = f.lead;
  pred_rear_ = f.rear;
}

std::vector<SignalInfo> DspHarnessController::signals() const {
  return {{"err_xh", "m", "tracking_error", "hip x relative to the leading foot minus its reference", 0, "", "", "x_h"},
          {"err_yh", "m", "tracking_error", "hip height relative to the leading foot minus its reference", 0, "", "",
           "y_h"},
          {"err_theta3", "rad", "tracking_error", "torso angle minus its reference", 0, "", "", "theta3"},
          {"s1", "", "sliding_surface", "sliding surface of x_h, s = de + 2 Lambda e + Lambda^2 int e (Mu & Wu 2004 eq. (14))", 1, "", "", ""},
          {"s2", "", "sliding_surface", "sliding surface of y_h", 2, "", "", ""},
          {"s3", "", "sliding_surface", "sliding surface of theta3", 3, "", "", ""},
          {"lambda_pred_x", "N", "predicted_ground_force", "rear-foot force of eq. (12b), world x", 0, "rear", "x", ""},
          {"lambda_pred_z", "N", "predicted_ground_force", "rear-foot force of eq. (12b), world z", 0, "rear", "z", ""},
          {"lead_pred_x", "N", "predicted_ground_force", "leading-foot force from the momentum balance, world x", 0,
           "lead", "x", ""},
          {"lead_pred_z", "N", "predicted_ground_force", "leading-foot force from the momentum balance, world z", 0,
           "lead", "z", ""}};
}

void DspHarnessController::signalValues(double* out) const {
  for (int i = 0; i < 3; ++i) out[i] = last_.e(i);
  for (int i = 0; i < 3; ++i) out[3 + i] = last_.s(i);
  out[6] = pred_rear_.x();
  out[7] = pred_rear_.y();
  out[8] = pred_lead_.x();
  out[9] = pred_lead_.y();
}

}  // namespace fivelink::controllers
