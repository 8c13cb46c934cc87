#include "controllers/walking_harness_controller.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>

#include "controllers/analytic_hybrid_sim.h"

namespace fivelink::controllers {

WalkingHarnessController::WalkingHarnessController(const model::FiveLinkModel& truth,
                                                   const model::FiveLinkModel& believed,
                                                   const gait::GaitFile& gait, model::Leg stance0,
                                                   const WalkingOptions& options)
    : truth_(truth), believed_(believed), gait_(gait),
      tracker_(believed_, gait.trajectory, options.gains, options.past_end), options_(options), stance_(stance0),
      stance0_(stance0) {
  if (!(options.arm_s > 0.0 && options.arm_s < 1.0))
    throw std::invalid_argument("law40: arm_s must be in (0, 1)");
  // ζ0* of the periodic orbit on the TRUE model: ṡ0* from the gait file.
  sdot0_star_ = gait.sdot0;
  const gait::TrajectoryPoint d0 = gait.trajectory.eval(0.0);
  const model::ChainModel& ch = truth_.chain(stance0);
  zeta0_predicted_ = (ch.massMatrix(d0.q) * d0.dq).sum() * sdot0_star_;
  if (gait.record.contains("predicted") && gait.record["predicted"].contains("zeta0_star"))
    zeta0_predicted_ = gait.record["predicted"]["zeta0_star"].get<double>();
}

model::ChainState WalkingHarnessController::initialState() const {
  const gait::TrajectoryPoint d0 = gait_.trajectory.eval(0.0);
  model::ChainState x;
  x.theta = d0.q;
  x.dtheta = d0.dq * (sdot0_star_ * options_.zeta_scale);
  return x;
}

void WalkingHarnessController::reset(const Observation& obs) {
  stance_ = obs.state.stance;
  cs_.s = 0.0;
  cs_.sdot = sdot0_star_ * options_.zeta_scale;
  zeta0_.clear();
  zeta0_.reserve(4096);
  s_at_touchdown_.clear();
  s_at_touchdown_.reserve(4096);
  rms_error_.clear();
  rms_error_.reserve(4096);
  // ζ0 of the first step, measured like every later one.
  zeta0_.push_back(truth_.floating(stance_).angularMomentumAbout(obs.state, obs.state.p_W_base));
  sum_sq_err_ = 0.0;
  n_err_ = 0;
  showReference(obs.state.theta);  // the trace row before the first step
}

void WalkingHarnessController::compute(const Observation& obs, double dt, model::Vec5& tau_joint) {
  const model::ChainState x{obs.state.theta, obs.state.dtheta};
  last_ = tracker_.step(x, stance_, cs_);
  last_theta_d_ = last_.error + x.theta;  // q_d(s) of this step (e = q_d − θ)
  tau_joint = last_.tau_joint;
  TimeScaleTracker::advance(cs_, last_.sddot, dt);
  sum_sq_err_ += last_.error.squaredNorm() / 5.0;
  ++n_err_;
}

void WalkingHarnessController::onTouchdown(const Observation& obs) {
  stance_ = obs.state.stance;
  s_at_touchdown_.push_back(cs_.s);
  rms_error_.push_back(n_err_ ? std::sqrt(sum_sq_err_ / n_err_) : 0.0);
  sum_sq_err_ = 0.0;
  n_err_ = 0;
  // ṡ from the measured ζ about the new stance foot (controller's belief).
  const double zeta_believed =
      believed_.floating(stance_).angularMomentumAbout(obs.state, obs.state.p_W_base);
  const gait::TrajectoryPoint d0 = gait_.trajectory.eval(0.0);
  const double denom = (believed_.chain(stance_).massMatrix(d0.q) * d0.dq).sum();
  cs_.s = 0.0;
  cs_.sdot = zeta_believed / denom;
  // The trace row of this step shows θ in the new chain: q_d and e likewise.
  showReference(obs.state.theta);
  zeta0_.push_back(truth_.floating(stance_).angularMomentumAbout(obs.state, obs.state.p_W_base));
}

void WalkingHarnessController::showReference(const model::Vec5& theta) {
  last_theta_d_ = tracker_.desired(cs_.s).q;
  last_.error = last_theta_d_ - theta;
}

void WalkingHarnessController::traceNames(std::vector<std::string>& names) const {
  names.insert(names.end(), {"s", "sdot"});
  for (int i = 1; i <= 5; ++i) names.push_back("err_theta" + std::to_string(i) + "[rad]");
  // The reference q_d(s) (seed 002 Fig. 2 draws it next to θ).
  for (int i = 1; i <= 5; ++i) names.push_back("ref_theta" + std::to_string(i));
}

void WalkingHarnessController::traceValues(double* out) const {
  out[0] = cs_.s;
  out[1] = cs_.sdot;
  for (int i = 0; i < 5; ++i) out[2 + i] = last_.error(i);
  for (int i = 0; i < 5; ++i) out[7 + i] = last_theta_d_(i);
}

int stepsToConverge(const std::vector<double>& z, double target, double tol) {
  if (z.empty() || target == 0.0) return -1;
  for (size_t k = 0; k < z.size(); ++k) {
    bool stays = true;
    for (size_t j = k; j < z.size(); ++j)
      if (std::abs(z[j] - target) > tol * std::abs(target)) stays = false;
    if (stays) return static_cast<int>(k);
  }
  return -1;
}

void WalkingHarnessController::metrics(nlohmann::json& out) const {
  out["zeta0"] = zeta0_;
  out["zeta0_sign_note"] = "ours: forward rotation positive; the seed's sign is the opposite (|zeta| compares)";
  out["zeta0_predicted"] = zeta0_predicted_;
  out["s_at_touchdown"] = s_at_touchdown_;
  out["rms_tracking_error_per_step"] = rms_error_;
  out["zeta0_layout"] = "zeta0[0]: the start; zeta0[k], k >= 1: just after touchdown k (= per_step[k-1].zeta0)";
  // Issue 6: converged = mean of the last 3 ζ0; steps_to_converge = the first
  // index after which ζ0 stays within 2 % of it. Settled: the last 3 agree
  // within 0.5 % (a drifting tail makes "converged" a moving target, and
  // steps_to_converge is then null). Null with fewer than 3 touchdowns.
  const size_t n = zeta0_.size();
  out["zeta0_converged"] = nullptr;
  out["zeta0_offset"] = nullptr;
  out["steps_to_converge"] = nullptr;
  out["zeta0_settled"] = false;
  if (n >= 4) {
    const double conv = (zeta0_[n - 1] + zeta0_[n - 2] + zeta0_[n - 3]) / 3.0;
    const double lo = std::min({zeta0_[n - 1], zeta0_[n - 2], zeta0_[n - 3]});
    const double hi = std::max({zeta0_[n - 1], zeta0_[n - 2], zeta0_[n - 3]});
    const bool settled = hi - lo <= 0.005 * std::abs(conv);
    out["zeta0_converged"] = conv;
    out["zeta0_offset"] = (conv - zeta0_predicted_) / zeta0_predicted_;
    out["zeta0_settled"] = settled;
    const int k = settled ? stepsToConverge(zeta0_, conv, 0.02) : -1;
    if (k >= 0) out["steps_to_converge"] = k;  // else null: not converged within the run
  }
  if (options_.analytic_steps > 0) {
    // The same start in the analytic hybrid simulation (rigid, instantaneous
    // impacts, pinned stance foot) on the TRUE model with the same controller.
    HybridSimOptions ho;
    ho.steps = options_.analytic_steps;
    ho.dt = 5e-4;
    TimeScaleState cs0;
    cs0.sdot = sdot0_star_ * options_.zeta_scale;
    const HybridSimResult sim = simulateHybrid(truth_, tracker_, initialState(), stance0_, cs0, ho);
    std::vector<double> za{sim.steps.empty() ? 0.0 : sim.steps.front().zeta0};
    za.insert(za.end(), sim.zeta0_after.begin(), sim.zeta0_after.end());
    out["zeta0_analytic"] = za;
    double worst = 0.0;
    const size_t m = std::min(za.size(), zeta0_.size());
    for (size_t k = 1; k < m; ++k) worst = std::max(worst, std::abs(zeta0_[k] - za[k]) / std::abs(za[k]));
    out["zeta0_engine_vs_analytic_max_rel"] = worst;
    out["zeta0_engine_vs_analytic_steps_compared"] = m > 0 ? m - 1 : 0;
    if (!sim.ok) out["analytic_failure"] = sim.failure;
  }
}

}  // namespace fivelink::controllers
