#include "controllers/dsp_harness_controller.h"

#include <cmath>

#include "controllers/dsp_factory.h"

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
  max_abs_e_.setZero();
  sum_sq_e_.setZero();
  tv_ = max_force_diff_ = sum_sq_force_diff_ = 0.0;
  force_diff_hist_ = ForceHistogram{};
  force_steps_without_contact_ = 0;
  n_ = 0;
  t_first_ = t_last_ = obs.t;
}

// One step of the chosen DSP law; the engine force comparison of issue 5 §5
// uses the estimated model's prediction at the measured state for the
// torques applied over the previous step (the forces the engine just reported).
void DspHarnessController::compute(const Observation& obs, double dt, model::Vec5& tau_joint) {
  const DspMeasurement m = measure(obs);
  const double t = std::min(obs.t, reference_->duration());
  last_ = controller_->compute(m, reference_->at(t), dt, state_);
  tau_joint = last_.tau_joint;
  const int lead = static_cast<int>(leading_), rear = 1 - lead;
  if (n_ > 0) {
    meas_lead_ = obs.foot_force_W[lead];
    meas_rear_ = obs.foot_force_W[rear];
    // (12b) assumes both feet on the ground: a step where MuJoCo has no
    // contact on a foot (the first one, feet placed at zero penetration) is
    // counted, not compared.
    if (obs.foot_contact[lead] && obs.foot_contact[rear]) {
      const double diff = std::max((meas_lead_ - pred_lead_).norm(), (meas_rear_ - pred_rear_).norm());
      max_force_diff_ = std::max(max_force_diff_, diff);
      sum_sq_force_diff_ += diff * diff;
      force_diff_hist_.add(diff);
    } else {
      ++force_steps_without_contact_;
    }
    tv_ += (last_.tau_joint - prev_tau_).cwiseAbs().sum();
  }
  const model::DspFootForces f = estimated_.footForces(m.theta, m.dtheta, last_.T);
  pred_lead_ = f.lead;
  pred_rear_ = f.rear;
  prev_tau_ = last_.tau_joint;
  for (int i = 0; i < 3; ++i) {
    max_abs_e_(i) = std::max(max_abs_e_(i), std::abs(last_.e(i)));
    sum_sq_e_(i) += last_.e(i) * last_.e(i);
  }
  ++n_;
  t_last_ = obs.t;
}

void DspHarnessController::traceNames(std::vector<std::string>& names) const {
  names.insert(names.end(), {"err_xh[m]", "err_yh[m]", "err_theta3[rad]", "s1", "s2", "s3",
                             "lambda_pred_x", "lambda_pred_z", "lead_pred_x", "lead_pred_z"});
}

void DspHarnessController::traceValues(double* out) const {
  for (int i = 0; i < 3; ++i) out[i] = last_.e(i);
  for (int i = 0; i < 3; ++i) out[3 + i] = last_.s(i);
  out[6] = pred_rear_.x();
  out[7] = pred_rear_.y();
  out[8] = pred_lead_.x();
  out[9] = pred_lead_.y();
}

void DspHarnessController::metrics(nlohmann::json& out) const {
  const double n = static_cast<double>(std::max<long>(n_, 1));
  const char* keys[3] = {"x_h", "y_h", "theta3"};
  for (int i = 0; i < 3; ++i) {
    out["max_abs_error"][keys[i]] = max_abs_e_(i);
    out["rms_error"][keys[i]] = std::sqrt(sum_sq_e_(i) / n);
  }
  const double T = t_last_ - t_first_;
  out["chattering"] = T > 0 ? tv_ / T : 0.0;
  out["reference_duration_s"] = reference_->duration();
  const long compared = force_diff_hist_.count;
  out["force_engine_vs_analytic"] = {
      {"max_N", max_force_diff_},
      {"rms_N", compared > 0 ? std::sqrt(sum_sq_force_diff_ / static_cast<double>(compared)) : 0.0},
      {"median_N", force_diff_hist_.quantile(0.5)},
      {"p99_N", force_diff_hist_.quantile(0.99)},
      {"steps_over_10N", force_diff_hist_.over(10.0)},
      {"steps_compared", compared},
      {"steps_without_contact", force_steps_without_contact_},
      {"note", "per step, max over the feet of |F_mujoco - F_(12b)| (N). The max comes from "
               "single steps where a loaded toe contact leaves MuJoCo's contact set; elsewhere "
               "about the 0.98 N weight of each 0.1 kg foot"}};
}

}  // namespace fivelink::controllers
