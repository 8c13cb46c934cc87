#include "hybrid/analytic_hybrid_sim.h"

namespace fivelink::controllers {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;  // θ, θ̇, s, ṡ

/// The tracker as the per-phase law of the pinned loop: ṡ' = s̈ (seed 002
/// eq. 40) alongside the chain, reset at impact (TimeScaleTracker::resetAtImpact).
struct TrackerLaw {
  const TimeScaleTracker& tracker;

  Vec12 rhs(const model::ChainModel& plant, model::Leg stance, const model::Mat5& S, const Vec12& x,
            double& max_abs_torque) const {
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
  double phase(const Vec12& x) const { return x(10); }
  double trackingError(const Vec12& x) const {
    return (tracker.gait().q(x(10)) - x.head<5>()).cwiseAbs().maxCoeff();
  }
  Vec12 afterImpact(const model::ChainState& post, model::Leg stance) const {
    const TimeScaleState cs = tracker.resetAtImpact(post, stance);
    Vec12 x;
    x << post.theta, post.dtheta, cs.s, cs.sdot;
    return x;
  }
};

}  // namespace

HybridSimResult simulateHybrid(const model::FiveLinkModel& plant, const TimeScaleTracker& tracker,
                               const model::ChainState& x0, model::Leg stance0,
                               const TimeScaleState& cs0, const HybridSimOptions& opt) {
  Vec12 x;
  x << x0.theta, x0.dtheta, cs0.s, cs0.sdot;
  return runPinnedHybrid("hybrid sim", plant, TrackerLaw{tracker}, x, stance0, opt);
}

}  // namespace fivelink::controllers
