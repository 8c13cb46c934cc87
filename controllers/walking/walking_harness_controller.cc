#include "controllers/walking/walking_harness_controller.h"

#include "controllers/walking/walking_signals.h"
#include "gait/gait_start.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>


namespace fivelink::controllers {

WalkingHarnessController::WalkingHarnessController(const model::FiveLinkModel& believed,
                                                   const gait::GaitFile& gait, model::Leg stance0,
                                                   const WalkingOptions& options)
    : believed_(believed), gait_(gait), tracker_(believed_, gait.trajectory, options.gains, options.past_end),
      options_(options), stance_(stance0), sdot0_star_(gait.sdot0) {
  if (!(options.arm_s > 0.0 && options.arm_s < 1.0))
    throw std::invalid_argument("law40: arm_s must be in (0, 1)");
}

model::ChainState WalkingHarnessController::initialState() const {
  return gait::gaitStartState(gait_, options_.zeta_scale);
}

TimeScaleState WalkingHarnessController::initialPhase() const {
  TimeScaleState cs;
  cs.sdot = sdot0_star_ * options_.zeta_scale;
  return cs;
}

void WalkingHarnessController::reset(const Observation& obs) {
  stance_ = obs.state.stance;
  cs_ = initialPhase();
  showReference(obs.state.theta);  // the trace row before the first step
}

void WalkingHarnessController::compute(const Observation& obs, double dt, model::Vec5& tau_joint) {
  const model::ChainState x{obs.state.theta, obs.state.dtheta};
  last_ = tracker_.step(x, stance_, cs_);
  last_theta_d_ = last_.error + x.theta;  // q_d(s) of this step (e = q_d − θ)
  tau_joint = last_.tau_joint;
  TimeScaleTracker::advance(cs_, last_.sddot, dt);
}

void WalkingHarnessController::onTouchdown(const Observation& obs) {
  stance_ = obs.state.stance;
  // ṡ from the measured ζ about the new stance foot (controller's belief).
  const double zeta_believed =
      believed_.floating(stance_).angularMomentumAbout(obs.state, obs.state.p_W_base);
  const gait::TrajectoryPoint d0 = gait_.trajectory.eval(0.0);
  const double denom = (believed_.chain(stance_).massMatrix(d0.q) * d0.dq).sum();
  cs_.s = 0.0;
  cs_.sdot = zeta_believed / denom;
  // The trace row of this step shows θ in the new chain: q_d and e likewise.
  showReference(obs.state.theta);
}

void WalkingHarnessController::showReference(const model::Vec5& theta) {
  last_theta_d_ = tracker_.desired(cs_.s).q;
  last_.error = last_theta_d_ - theta;
}

std::vector<SignalInfo> WalkingHarnessController::signals() const {
  return phaseTrackingSignals("time-scale phase s of seed 002 eq. (40)");
}

void WalkingHarnessController::signalValues(double* out) const {
  out[0] = cs_.s;
  out[1] = cs_.sdot;
  for (int i = 0; i < 5; ++i) out[2 + i] = last_.error(i);
  for (int i = 0; i < 5; ++i) out[7 + i] = last_theta_d_(i);
}

}  // namespace fivelink::controllers
