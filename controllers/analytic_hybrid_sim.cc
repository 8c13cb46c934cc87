#include "controllers/analytic_hybrid_sim.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/impact.h"

namespace fivelink::controllers {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;  // θ, θ̇, s, ṡ

struct Rhs {
  const model::ChainModel& plant;
  const TimeScaleTracker& tracker;
  model::Leg stance;
  model::Mat5 S;
  mutable double max_abs_torque = 0.0;

  Vec12 operator()(const Vec12& x) const {
    model::ChainState cs{x.head<5>(), x.segment<5>(5)};
    const TimeScaleCommand cmd = tracker.step(cs, stance, {x(10), x(11)});
    max_abs_torque = std::max(max_abs_torque, cmd.tau_joint.cwiseAbs().maxCoeff());
    Vec12 dx;
    dx.head<5>() = cs.dtheta;
    dx.segment<5>(5) = plant.forwardDynamics(cs.theta, cs.dtheta, S * cmd.tau_joint);
    dx(10) = x(11);
    dx(11) = cmd.sddot;
    return dx;
  }
};

Vec12 rk4(const Rhs& f, const Vec12& x, double h) {
  const Vec12 k1 = f(x);
  const Vec12 k2 = f(x + 0.5 * h * k1);
  const Vec12 k3 = f(x + 0.5 * h * k2);
  const Vec12 k4 = f(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

HybridSimResult simulateHybrid(const model::FiveLinkModel& plant, const TimeScaleTracker& tracker,
                               const model::ChainState& x0, model::Leg stance0,
                               const TimeScaleState& cs0, const HybridSimOptions& opt) {
  if (!(opt.dt > 0.0 && opt.dt <= 0.05)) {
    throw std::invalid_argument(fmt::format("hybrid sim: dt = {} is outside (0, 0.05]", opt.dt));
  }
  if (!(opt.steps >= 1 && opt.steps <= 10000)) {
    throw std::invalid_argument(
        fmt::format("hybrid sim: steps = {} is outside [1, 10000]", opt.steps));
  }
  HybridSimResult res;
  model::Leg stance = stance0;
  model::Vec2 foot_W = model::Vec2::Zero();
  Vec12 x;
  x << x0.theta, x0.dtheta, cs0.s, cs0.sdot;
  const model::Mat5 S = model::jointTorqueMap();

  for (int step = 0; step < opt.steps; ++step) {
    const model::ChainModel& chain = plant.chain(stance);
    Rhs f{chain, tracker, stance, S};
    HybridStep rec;
    rec.stance = stance;
    rec.foot_W = foot_W;
    rec.zeta0 = chain.zeta(x.head<5>(), x.segment<5>(5));
    double t = 0.0;
    bool impacted = false;
    while (t < opt.max_step_time) {
      const Vec12 xn = rk4(f, x, opt.dt);
      if (!xn.allFinite()) {
        res.ok = false;
        res.failure = fmt::format("step {}: state became non-finite at t = {:.4f} s", step, t);
        res.steps.push_back(rec);
        return res;
      }
      const double y_old = chain.swingFoot(x.head<5>()).y();
      const double y_new = chain.swingFoot(xn.head<5>()).y();
      if (y_new <= 0.0 && y_old > 0.0 && xn(10) > opt.min_impact_s) {
        // Bisection on the step length for y(h) = 0.
        double lo = 0.0, hi = opt.dt;
        for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (chain.swingFoot(rk4(f, x, mid).head<5>()).y() > 0.0) lo = mid; else hi = mid;
        }
        x = rk4(f, x, hi);
        t += hi;
        impacted = true;
        break;
      }
      x = xn;
      t += opt.dt;
      rec.max_abs_error = std::max(
          rec.max_abs_error, (tracker.gait().q(x(10)) - x.head<5>()).cwiseAbs().maxCoeff());
      if (chain.hip(x.head<5>()).y() < opt.min_hip_height) {
        res.ok = false;
        res.failure = fmt::format("step {}: fell (hip below {} m) at t = {:.4f} s", step,
                                  opt.min_hip_height, t);
        res.steps.push_back(rec);
        return res;
      }
    }
    rec.duration = t;
    rec.s_at_impact = x(10);
    rec.zeta_minus = chain.zeta(x.head<5>(), x.segment<5>(5));
    rec.max_abs_torque = f.max_abs_torque;
    if (!impacted) {
      res.ok = false;
      res.failure = fmt::format("step {}: no impact within {} s", step, opt.max_step_time);
      res.steps.push_back(rec);
      return res;
    }
    res.steps.push_back(rec);
    model::FloatingState pre;
    pre.stance = stance;
    pre.p_W_base = foot_W;
    pre.theta = x.head<5>();
    pre.dtheta = x.segment<5>(5);
    const model::ImpactResult imp = model::rigidImpact(pre, plant);
    stance = imp.post.stance;
    foot_W = imp.post.p_W_base;
    const model::ChainState post{imp.post.theta, imp.post.dtheta};
    const TimeScaleState cs = tracker.resetAtImpact(post, stance);
    x << post.theta, post.dtheta, cs.s, cs.sdot;
    res.zeta0_after.push_back(plant.chain(stance).zeta(post.theta, post.dtheta));
  }
  return res;
}

}  // namespace fivelink::controllers
