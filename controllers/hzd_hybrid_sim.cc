#include "controllers/hzd_hybrid_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/impact.h"

namespace fivelink::controllers {
namespace {

using Vec10 = Eigen::Matrix<double, 10, 1>;  // θ, θ̇

struct Rhs {
  const model::ChainModel& plant;
  const HzdOutputLaw& law;
  model::Leg stance;
  model::Mat5 S;
  mutable double max_abs_torque = 0.0;

  Vec10 operator()(const Vec10& x) const {
    const model::ChainState cs{x.head<5>(), x.tail<5>()};
    const HzdCommand cmd = law.step(cs, stance);
    max_abs_torque = std::max(max_abs_torque, cmd.tau_joint.cwiseAbs().maxCoeff());
    Vec10 dx;
    dx.head<5>() = cs.dtheta;
    dx.tail<5>() = plant.forwardDynamics(cs.theta, cs.dtheta, S * cmd.tau_joint);
    return dx;
  }
};

Vec10 rk4(const Rhs& f, const Vec10& x, double h) {
  const Vec10 k1 = f(x);
  const Vec10 k2 = f(x + 0.5 * h * k1);
  const Vec10 k3 = f(x + 0.5 * h * k2);
  const Vec10 k4 = f(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

HzdSimResult simulateHzd(const model::FiveLinkModel& plant, const HzdOutputLaw& law, const model::ChainState& x0,
                         model::Leg stance0, const HzdSimOptions& opt) {
  if (!(opt.dt > 0.0 && opt.dt <= 0.05))
    throw std::invalid_argument(fmt::format("hzd sim: dt = {} is outside (0, 0.05]", opt.dt));
  if (!(opt.steps >= 1 && opt.steps <= 10000))
    throw std::invalid_argument(fmt::format("hzd sim: steps = {} is outside [1, 10000]", opt.steps));
  const gait::HzdGait& g = law.gait();
  auto phase_s = [&](const Vec10& x) { return g.phaseOf(g.phase(x.head<5>())); };
  HzdSimResult res;
  model::Leg stance = stance0;
  Vec10 x;
  x << x0.theta, x0.dtheta;
  const model::Mat5 S = model::jointTorqueMap();
  for (int step = 0; step < opt.steps; ++step) {
    const model::ChainModel& chain = plant.chain(stance);
    Rhs f{chain, law, stance, S};
    HzdSimStep rec;
    rec.stance = stance;
    rec.sigma_plus = chain.zeta(x.head<5>(), x.tail<5>());
    double t = 0.0;
    bool impacted = false;
    while (t < opt.max_step_time) {
      const Vec10 xn = rk4(f, x, opt.dt);
      if (!xn.allFinite()) {
        res.ok = false;
        res.failure = fmt::format("step {}: state became non-finite at t = {:.4f} s", step, t);
        res.steps.push_back(rec);
        return res;
      }
      const double y_old = chain.swingFoot(x.head<5>()).y();
      const double y_new = chain.swingFoot(xn.head<5>()).y();
      if (y_new <= 0.0 && y_old > 0.0 && phase_s(xn) > opt.min_impact_s) {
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
      rec.max_abs_output = std::max(rec.max_abs_output, g.output(x.head<5>()).cwiseAbs().maxCoeff());
      if (chain.hip(x.head<5>()).y() < opt.min_hip_height) {
        res.ok = false;
        res.failure = fmt::format("step {}: fell (hip below {} m) at t = {:.4f} s", step, opt.min_hip_height, t);
        res.steps.push_back(rec);
        return res;
      }
    }
    rec.duration = t;
    rec.s_at_impact = phase_s(x);
    rec.sigma_minus = chain.zeta(x.head<5>(), x.tail<5>());
    rec.max_abs_torque = f.max_abs_torque;
    res.steps.push_back(rec);
    if (!impacted) {
      res.ok = false;
      res.failure = fmt::format("step {}: no impact within {} s", step, opt.max_step_time);
      return res;
    }
    model::FloatingState pre;
    pre.stance = stance;
    pre.theta = x.head<5>();
    pre.dtheta = x.tail<5>();
    const model::ImpactResult imp = model::rigidImpact(pre, plant);
    stance = imp.post.stance;
    x << imp.post.theta, imp.post.dtheta;
    res.sigma_after.push_back(plant.chain(stance).zeta(imp.post.theta, imp.post.dtheta));
  }
  return res;
}

}  // namespace fivelink::controllers
