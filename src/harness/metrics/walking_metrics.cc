#include "harness/metrics/walking_metrics.h"

#include <algorithm>
#include <cmath>

namespace fivelink::harness {

WalkingMetrics::WalkingMetrics(const model::FiveLinkModel& truth, const ContactMetrics& contact,
                               std::optional<double> zeta0_predicted, std::optional<double> rate_predicted,
                               std::optional<double> stair_x, int phase_signal, int max_steps)
    : truth_(truth), contact_(contact), zeta0_predicted_(zeta0_predicted), rate_predicted_(rate_predicted),
      stair_x_(stair_x),
      phase_signal_(phase_signal), joint_map_(model::jointTorqueMap()) {
  const size_t n = max_steps > 0 ? static_cast<size_t>(max_steps) + 1 : 4096;
  steps_.reserve(n);
  zeta0_.reserve(n + 1);
  s_at_touchdown_.reserve(n);
}

void WalkingMetrics::onStart(const StepSample& initial) {
  const controllers::Observation& obs = *initial.obs;
  zeta0_.push_back(truth_.floating(obs.state.stance).angularMomentumAbout(obs.state, obs.state.p_W_base));
  step_start_t_ = initial.t;
  last_t_ = initial.t;
  step_start_x_ = (*initial.foot_W)[static_cast<int>(initial.stance)].x();
}

void WalkingMetrics::onStep(const StepSample& s) {
  const ContactFlags& f = contact_.flags();
  const auto& contacts = *s.contacts;
  const int st = static_cast<int>(s.stance), sw = 1 - st;
  for (int k = 0; k < 2; ++k) {
    if (!f.loaded[k]) continue;
    const double ratio = contacts[k].frictionRatio();
    if (f.single_support)
      current_.max_friction_ratio = std::max(current_.max_friction_ratio, ratio);
    else
      current_.max_friction_ratio_transfer = std::max(current_.max_friction_ratio_transfer, ratio);
  }
  const double h = (*s.foot_W)[sw].y() - (*s.foot_W)[st].y();
  current_.peak_swing_height = std::max(current_.peak_swing_height, h);
  if (f.settled && f.single_support)
    current_.min_normal_force =
        std::min(current_.min_normal_force, contacts[st].inContact() ? contacts[st].contact_normal : 0.0);
  if (f.settled)
    for (const engine::FootContact& fc : contacts)
      current_.peak_normal_force = std::max(current_.peak_normal_force, fc.contact_normal);
  for (int j = 0; j < 5; ++j) current_.peak_torque[j] = std::max(current_.peak_torque[j], std::abs((*s.tau)(j)));
  // Actuator power Σ_j |τ_j ω_j|, ω = Sᵀθ̇, held over the step just taken.
  const model::Vec5 omega = joint_map_.transpose() * s.obs->state.dtheta;
  current_.actuator_work += (omega.array() * s.tau->array()).abs().sum() * (s.t - last_t_);
  last_t_ = s.t;
  current_.stance_slip_mm = contact_.currentSlipMm(s.stance);
}

void WalkingMetrics::onTouchdown(const TouchdownEvent& e) {
  current_.t_touchdown = e.t;
  current_.duration = e.t - step_start_t_;
  current_.length = e.x_touchdown - step_start_x_;
  current_.x_touchdown = e.x_touchdown;
  steps_.push_back(current_);
  current_ = StepRecord{};
  step_start_t_ = e.t;
  step_start_x_ = e.x_touchdown;
  if (stair_x_ && stair_touchdown_ < 0 && e.x_touchdown >= *stair_x_) stair_touchdown_ = static_cast<int>(steps_.size());
  if (phase_signal_ >= 0) s_at_touchdown_.push_back(e.signals[phase_signal_]);
  const controllers::Observation& obs = *e.obs_new_stance;
  zeta0_.push_back(truth_.floating(e.new_stance).angularMomentumAbout(obs.state, obs.state.p_W_base));
}

WalkingResult WalkingMetrics::result(bool fell) const {
  WalkingResult r;
  r.steps = steps_;
  r.zeta0 = zeta0_;
  r.s_at_touchdown = s_at_touchdown_;
  r.zeta0_predicted = zeta0_predicted_;
  // Convergence: the return map ζ(k+1) = a + b ζ(k) fitted over the tail
  // (gait/return_map_fit.h), from the first touchdown; with a stair, from
  // the touchdown after the first one past the edge (the step from that
  // one still starts with the swing foot below: only then do both feet walk
  // the upper level, on the map the run settles on).
  // steps_to_converge counts against the fitted fixed point; a run that did
  // not complete makes no convergence claim.
  r.rate_predicted = rate_predicted_;
  if (fell) {
    r.convergence.state = "not_completed";
    r.convergence.reason = "the run did not complete";
  } else {
    gait::ReturnMapOptions o;
    o.band = kConvergenceBand;
    if (stair_touchdown_ > 0) o.first = stair_touchdown_ + 1;
    r.convergence = gait::fitReturnMap(zeta0_, o);
  }
  r.zeta0_converged = r.convergence.fixed_point;
  r.steps_to_converge = r.convergence.steps_to_converge;
  r.zeta0_settled = r.steps_to_converge.has_value();
  if (r.zeta0_converged && zeta0_predicted_)
    r.zeta0_offset = (*r.zeta0_converged - *zeta0_predicted_) / *zeta0_predicted_;
  // steps_to_reconverge: touchdowns from the first past the stair edge
  // (zeta0 index k_s) until ζ0 stays in the band (0 if it never left).
  r.stair = stair_x_.has_value();
  if (stair_touchdown_ > 0) r.stair_touchdown = stair_touchdown_;
  if (stair_touchdown_ > 0 && r.steps_to_converge) r.steps_to_reconverge = std::max(0, *r.steps_to_converge - stair_touchdown_);
  if (!steps_.empty()) {
    double work = 0.0, length = 0.0, peak = 0.0;
    for (const StepRecord& st : steps_) {
      work += st.actuator_work;
      length += st.length;
      for (double p : st.peak_torque) peak = std::max(peak, p);
    }
    r.actuator_work_per_step = work / static_cast<double>(steps_.size());
    const double weight = truth_.chain(model::Leg::kLeft).totalMass() * truth_.params().gravity;
    if (length > 0.0) r.cost_of_transport = work / (weight * length);
    r.peak_torque = peak;
  }
  return r;
}

}  // namespace fivelink::harness
