#include "gait/hzd/hzd_invariance.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/impact.h"

namespace fivelink::gait {

HzdImpact manifoldImpact(const model::FiveLinkModel& model, const HzdGait& gait, model::Leg stance) {
  const TrajectoryPoint pre = gait.manifold(gait.thetaMinus());
  model::FloatingState s;
  s.stance = stance;
  s.theta = pre.q;
  s.dtheta = pre.dq;
  const model::ImpactResult r = model::rigidImpact(s, model);
  HzdImpact out;
  out.q_minus = pre.q;
  out.dq_minus = pre.dq;
  out.q_plus = r.post.theta;
  out.dq_plus = r.post.dtheta;
  out.impulse = r.impulse;
  return out;
}

HzdGait closeHybridInvariance(const model::FiveLinkModel& model, const HzdGait& gait, model::Leg stance) {
  HzdGait g = gait;
  const int m = g.degree();
  // q⁻ depends on θ⁻ and α_M only, so q⁺ and θ⁺ follow directly.
  Vec5 rhs;
  rhs << g.alpha().col(m) - g.h0(), g.thetaMinus() - g.c0();
  const Vec5 q_minus = g.Hinv() * rhs;
  const Vec5 q_plus = model::relabelMatrix() * q_minus + model::relabelOffset();
  g.setThetaPlus(g.c0() + g.c().dot(q_plus));
  if (!(std::abs(g.thetaSpan()) >= 1e-3))
    throw std::invalid_argument(fmt::format(
        "hzd gait: the impact maps theta_minus = {} to theta_plus = {}: the phase does not move over a step",
        g.thetaMinus(), g.thetaPlus()));
  // λ⁻ depends on θ⁺ through θ⁻ − θ⁺: evaluate it with the θ⁺ just set.
  const HzdImpact imp = manifoldImpact(model, g, stance);
  const double theta_dot_plus = g.c().dot(imp.dq_plus);
  if (!(std::abs(theta_dot_plus) > 1e-12))
    throw std::invalid_argument("hzd gait: c . qdot+ = 0 after impact: the phase does not advance");
  BezierCoeffs a = g.alpha();
  a.col(0) = g.h0() + g.H0() * q_plus;
  a.col(1) = a.col(0) + (g.thetaSpan() / m) * (g.H0() * imp.dq_plus) / theta_dot_plus;
  g.setAlpha(a);
  return g;
}

}  // namespace fivelink::gait
