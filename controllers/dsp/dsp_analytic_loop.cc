#include "controllers/dsp/dsp_analytic_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::controllers {
namespace {

struct Deriv {
  Vec5 dth, ddth;
};

Deriv f(const model::DspModel& m, const Vec5& th, const Vec5& dth, const Vec5& T, double w) {
  return {dth, m.solveKkt(th, dth, T, w).ddtheta};
}

DspMeasurement measure(const model::DspModel& truth, const Vec5& th, const Vec5& dth) {
  DspMeasurement m;
  m.theta = th;
  m.dtheta = dth;
  m.p = truth.p(th);
  m.dp = truth.R(th) * dth;
  return m;
}

double frictionRatio(const model::Vec2& F) {
  return F(1) > 0.0 ? std::abs(F(0)) / F(1) : std::numeric_limits<double>::infinity();
}

}  // namespace

model::ChainState initialDspState(const model::DspModel& truth, const gait::DspReference& ref) {
  const DspReferencePoint r0 = ref.at(0.0);
  model::ChainState s;
  s.theta = truth.inverseKinematics(r0.p);
  s.dtheta = truth.dthetaFromDp(s.theta, r0.dp);
  return s;
}

DspRunResult runDspAnalyticLoop(const model::DspModel& truth, const DspController& ctrl,
                                const gait::DspReference& ref, const DspAnalyticLoopOptions& opt) {
  if (!(opt.dt > 0.0 && opt.dt <= 0.01)) {
    throw std::invalid_argument(
        fmt::format("dsp_analytic_loop: dt = {} s is outside (0, 0.01]", opt.dt));
  }
  if (!(opt.baumgarte_rate >= 0.0 && opt.baumgarte_rate <= 1e3) || opt.record_every < 0) {
    throw std::invalid_argument(
        "dsp_analytic_loop: baumgarte_rate must be in [0, 1e3] 1/s and record_every >= 0");
  }
  const double duration = opt.duration > 0.0 ? opt.duration : ref.duration();
  const int n = static_cast<int>(std::llround(duration / opt.dt));
  const double w = opt.baumgarte_rate;

  DspRunResult res;
  DspRunMetrics& M = res.metrics;
  if (opt.record_every > 0) res.trace.reserve(n / opt.record_every + 2);
  M.min_normal_force_lead = M.min_normal_force_rear = std::numeric_limits<double>::infinity();

  const DspReferencePoint r0 = ref.at(0.0);
  const model::ChainState s0 = initialDspState(truth, ref);
  Vec5 th = s0.theta;
  Vec5 dth = s0.dtheta;
  DspControllerState state;
  ctrl.reset(measure(truth, th, dth), r0, state);

  Vec3 sq = Vec3::Zero();
  Vec5 tau_prev = Vec5::Zero();
  for (int k = 0; k <= n; ++k) {
    const double t = k * opt.dt;
    const DspReferencePoint r = ref.at(t);
    const DspMeasurement meas = measure(truth, th, dth);
    const DspControlOutput out = ctrl.compute(meas, r, opt.dt, state);
    if (!out.T.allFinite() || !th.allFinite() || !dth.allFinite()) {
      throw std::runtime_error(fmt::format(
          "dsp_analytic_loop: controller '{}' produced a non-finite state at t = {} s",
          ctrl.name(), t));
    }
    // Metrics at the start of every step (and at the final time).
    const Vec3 e = (meas.p - r.p).cwiseAbs();
    M.max_abs_error = M.max_abs_error.cwiseMax(e);
    sq += e.cwiseProduct(e);
    M.max_abs_torque = M.max_abs_torque.cwiseMax(out.tau_joint.cwiseAbs());
    if (k > 0) M.chattering += (out.tau_joint - tau_prev).cwiseAbs().sum();
    tau_prev = out.tau_joint;
    const model::DspFootForces F = truth.footForces(th, dth, out.T);
    M.min_normal_force_lead = std::min(M.min_normal_force_lead, F.lead(1));
    M.min_normal_force_rear = std::min(M.min_normal_force_rear, F.rear(1));
    M.max_friction_ratio_lead = std::max(M.max_friction_ratio_lead, frictionRatio(F.lead));
    M.max_friction_ratio_rear = std::max(M.max_friction_ratio_rear, frictionRatio(F.rear));
    M.max_lead_cop_offset =
        std::max(M.max_lead_cop_offset, F.lead(1) > 0.0
                                            ? std::abs(out.tau_joint(0)) / F.lead(1)
                                            : std::numeric_limits<double>::infinity());
    M.max_condition_number = std::max(M.max_condition_number, truth.conditionNumber(th));
    M.max_constraint_violation = std::max(M.max_constraint_violation, truth.phi(th).norm());
    if (opt.record_every > 0 && (k % opt.record_every == 0 || k == n)) {
      res.trace.push_back({t, meas.p, r.p, out.s, th, out.tau_joint, F.lead, F.rear});
    }
    if (k == n) break;
    // RK4 with T held over [t, t + dt).
    const double h = opt.dt;
    const Deriv k1 = f(truth, th, dth, out.T, w);
    const Deriv k2 = f(truth, th + 0.5 * h * k1.dth, dth + 0.5 * h * k1.ddth, out.T, w);
    const Deriv k3 = f(truth, th + 0.5 * h * k2.dth, dth + 0.5 * h * k2.ddth, out.T, w);
    const Deriv k4 = f(truth, th + h * k3.dth, dth + h * k3.ddth, out.T, w);
    th += h / 6.0 * (k1.dth + 2 * k2.dth + 2 * k3.dth + k4.dth);
    dth += h / 6.0 * (k1.ddth + 2 * k2.ddth + 2 * k3.ddth + k4.ddth);
  }
  M.steps = n;
  M.rms_error = (sq / (n + 1)).cwiseSqrt();
  M.chattering /= duration;
  M.max_friction_ratio = std::max(M.max_friction_ratio_lead, M.max_friction_ratio_rear);
  return res;
}

}  // namespace fivelink::controllers
