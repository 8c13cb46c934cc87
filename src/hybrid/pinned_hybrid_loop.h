#pragma once
/// The loop of the analytic hybrid simulations (analytic_hybrid_sim.h under
/// the time-scale tracker, hzd_hybrid_sim.h under the HZD output law): RK4 of
/// the pinned-foot chain
///   D(θ)θ̈ + C(θ,θ̇)θ̇ + G(θ) = S τ_joint              (seed 000 Appendix, seed 002 eq. 1)
/// with the per-phase law evaluated at every RK4 stage, until the swing foot
/// reaches y = 0 moving down past phase min_impact_s (the touchdown located to
/// 1e-15 s by bisection on the last step); then model::rigidImpact and
/// relabelling (seed 002 eqs. 4–6), and the law's state reset. Stance foot
/// pinned: slip and lift-off are the gait's domain checks, not modelled.
/// Units: s, m, rad.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "model/five_link_model.h"
#include "model/impact.h"

namespace fivelink::controllers {

struct PinnedSimOptions {
  double dt = 1e-3;            ///< RK4 step (s), (0, 0.05]
  int steps = 10;              ///< impacts to simulate, [1, 10000]
  double max_step_time = 5.0;  ///< a step longer than this is a failure (s)
  double min_hip_height = 0.3; ///< below this the robot has fallen (m)
  double min_impact_s = 0.5;   ///< touchdowns at phase s below this are ignored (scuffing at lift-off)
};

/// One step as the loop measures it.
struct PinnedStep {
  model::Leg stance = model::Leg::kLeft;
  model::Vec2 foot_W = model::Vec2::Zero();  ///< world position of the stance foot
  double zeta_plus = 0.0;       ///< ζ at the start of the step (our sign), kg·m²/s
  double zeta_minus = 0.0;      ///< ζ just before the step's impact
  double duration = 0.0;        ///< s
  double s_at_impact = 0.0;     ///< the law's phase at touchdown
  double max_abs_error = 0.0;   ///< max of the law's tracking error at the RK4 steps (rad)
  double max_abs_torque = 0.0;  ///< max |τ_joint| at the RK4 stages (N·m)
};

struct PinnedRun {
  std::vector<PinnedStep> steps;  ///< the steps reached (all but a failed last one end with an impact)
  bool ok = true;
  std::string failure;            ///< why the run stopped early
  std::vector<double> zeta_after; ///< ζ after each impact: zeta_after[k] starts step k+1
};

template <class X, class F>
X pinnedRk4(const F& f, const X& x, double h) {
  const X k1 = f(x);
  const X k2 = f(x + 0.5 * h * k1);
  const X k3 = f(x + 0.5 * h * k2);
  const X k4 = f(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// Simulates from state x (θ, θ̇, then the law's own state), stance leg
/// `stance0`, foot at the world origin. `Law` gives, for X:
///   X rhs(const model::ChainModel& plant, model::Leg stance, const model::Mat5& S, const X& x,
///         double& max_abs_torque) const;      // ẋ, raising max_abs_torque to |τ_joint|
///   double phase(const X& x) const;           // s
///   double trackingError(const X& x) const;   // rad
///   X afterImpact(const model::ChainState& post, model::Leg stance) const;
/// `who` starts the messages of bad options ("WHO: dt = ... is outside ...").
template <class X, class Law>
PinnedRun runPinnedHybrid(const char* who, const model::FiveLinkModel& plant, const Law& law, X x,
                          model::Leg stance0, const PinnedSimOptions& opt) {
  if (!(opt.dt > 0.0 && opt.dt <= 0.05))
    throw std::invalid_argument(fmt::format("{}: dt = {} is outside (0, 0.05]", who, opt.dt));
  if (!(opt.steps >= 1 && opt.steps <= 10000))
    throw std::invalid_argument(fmt::format("{}: steps = {} is outside [1, 10000]", who, opt.steps));
  PinnedRun res;
  model::Leg stance = stance0;
  model::Vec2 foot_W = model::Vec2::Zero();
  const model::Mat5 S = model::jointTorqueMap();
  for (int step = 0; step < opt.steps; ++step) {
    const model::ChainModel& chain = plant.chain(stance);
    double max_abs_torque = 0.0;
    const auto f = [&](const X& y) { return law.rhs(chain, stance, S, y, max_abs_torque); };
    PinnedStep rec;
    rec.stance = stance;
    rec.foot_W = foot_W;
    rec.zeta_plus = chain.zeta(x.template head<5>(), x.template segment<5>(5));
    double t = 0.0;
    bool impacted = false;
    while (t < opt.max_step_time) {
      const X xn = pinnedRk4(f, x, opt.dt);
      if (!xn.allFinite()) {
        res.ok = false;
        res.failure = fmt::format("step {}: state became non-finite at t = {:.4f} s", step, t);
        res.steps.push_back(rec);
        return res;
      }
      const double y_old = chain.swingFoot(x.template head<5>()).y();
      const double y_new = chain.swingFoot(xn.template head<5>()).y();
      if (y_new <= 0.0 && y_old > 0.0 && law.phase(xn) > opt.min_impact_s) {
        // Bisection on the step length for y(h) = 0.
        double lo = 0.0, hi = opt.dt;
        for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (chain.swingFoot(pinnedRk4(f, x, mid).template head<5>()).y() > 0.0) lo = mid; else hi = mid;
        }
        x = pinnedRk4(f, x, hi);
        t += hi;
        impacted = true;
        break;
      }
      x = xn;
      t += opt.dt;
      rec.max_abs_error = std::max(rec.max_abs_error, law.trackingError(x));
      if (chain.hip(x.template head<5>()).y() < opt.min_hip_height) {
        res.ok = false;
        res.failure = fmt::format("step {}: fell (hip below {} m) at t = {:.4f} s", step, opt.min_hip_height, t);
        res.steps.push_back(rec);
        return res;
      }
    }
    rec.duration = t;
    rec.s_at_impact = law.phase(x);
    rec.zeta_minus = chain.zeta(x.template head<5>(), x.template segment<5>(5));
    rec.max_abs_torque = max_abs_torque;
    res.steps.push_back(rec);
    if (!impacted) {
      res.ok = false;
      res.failure = fmt::format("step {}: no impact within {} s", step, opt.max_step_time);
      return res;
    }
    model::FloatingState pre;
    pre.stance = stance;
    pre.p_W_base = foot_W;
    pre.theta = x.template head<5>();
    pre.dtheta = x.template segment<5>(5);
    const model::ImpactResult imp = model::rigidImpact(pre, plant);
    stance = imp.post.stance;
    foot_W = imp.post.p_W_base;
    const model::ChainState post{imp.post.theta, imp.post.dtheta};
    x = law.afterImpact(post, stance);
    res.zeta_after.push_back(plant.chain(stance).zeta(post.theta, post.dtheta));
  }
  return res;
}

}  // namespace fivelink::controllers
