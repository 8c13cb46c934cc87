#include "hybrid/hzd_hybrid_sim.h"

namespace fivelink::controllers {
namespace {

using Vec10 = Eigen::Matrix<double, 10, 1>;  // θ, θ̇

/// The HZD output law as the per-phase law of the pinned loop: no state of
/// its own, nothing reset at impact; its phase is s(q) of the gait.
struct OutputLaw {
  const HzdOutputLaw& law;

  Vec10 rhs(const model::ChainModel& plant, model::Leg stance, const model::Mat5& S, const Vec10& x,
            double& max_abs_torque) const {
    const model::ChainState cs{x.head<5>(), x.tail<5>()};
    const HzdCommand cmd = law.step(cs, stance);
    max_abs_torque = std::max(max_abs_torque, cmd.tau_joint.cwiseAbs().maxCoeff());
    Vec10 dx;
    dx.head<5>() = cs.dtheta;
    dx.tail<5>() = plant.forwardDynamics(cs.theta, cs.dtheta, S * cmd.tau_joint);
    return dx;
  }
  double phase(const Vec10& x) const { return law.gait().phaseOf(law.gait().phase(x.head<5>())); }
  double trackingError(const Vec10& x) const { return law.gait().output(x.head<5>()).cwiseAbs().maxCoeff(); }
  Vec10 afterImpact(const model::ChainState& post, model::Leg) const {
    Vec10 x;
    x << post.theta, post.dtheta;
    return x;
  }
};

}  // namespace

HzdSimResult simulateHzd(const model::FiveLinkModel& plant, const HzdOutputLaw& law, const model::ChainState& x0,
                         model::Leg stance0, const HzdSimOptions& opt) {
  Vec10 x;
  x << x0.theta, x0.dtheta;
  return runPinnedHybrid("hzd sim", plant, OutputLaw{law}, x, stance0, opt);
}

}  // namespace fivelink::controllers
