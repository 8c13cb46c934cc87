#pragma once
/// Input-output linearisation of an HZD gait's outputs (docs/hzd.md "The
/// controller"; Westervelt, Grizzle and Koditschek 2003, §III):
///   y = h(q) = h0 + H0 q − h_d(s(q)),  ẏ = J(q) q̇,  J = H0 − h_d'(s) cᵀ/(θ⁻ − θ⁺),
///   ÿ = L_f²h + L_gL_f h · u,
///   L_gL_f h = J D⁻¹ S,   L_f²h = −J D⁻¹(C q̇ + G) − h_d''(s) (c·q̇)²/(θ⁻ − θ⁺)²,
/// with D, C, G the believed model's (seed 000 Appendix) and S the four
/// actuated columns of model::jointTorqueMap(). The law
///   u = (L_gL_f h)⁻¹ (v − L_f²h),   v = −K_P y/ε² − K_D ẏ/ε
/// makes ÿ = v on the believed model: each output obeys
/// ε²ÿ + K_D ε ẏ + K_P y = 0, poles at (−K_D ± √(K_D² − 4K_P))/(2ε).
/// The PD replaces the paper's finite-time v = ψ(y, εẏ)/ε² (the common
/// substitute); K_P = 1, K_D = 2 is a double pole at −1/ε.
/// Optionally u is clipped to ±torque_limit (the robot's actuator limit).
#include <limits>

#include "gait/hzd/hzd_gait.h"
#include "model/five_link_model.h"

namespace fivelink::controllers {

struct HzdGains {
  double kp = 1.0;       ///< K_P, (0, 1e3]
  double kd = 2.0;       ///< K_D, (0, 1e3]
  double epsilon = 0.05; ///< ε (s), (0, 1]
};

struct HzdCommand {
  /// Joint torques (N·m), model::jointTorqueMap() order: 0 stance ankle (0), 1..4 the actuated joints.
  model::Vec5 tau_joint = model::Vec5::Zero();
  gait::Vec4 y = gait::Vec4::Zero(), dy = gait::Vec4::Zero();  ///< outputs (rad) and rates (rad/s)
  double s = 0.0;          ///< phase s(q)
  bool saturated = false;  ///< some |u_j| was clipped to the torque limit
};

class HzdOutputLaw {
 public:
  /// Throws std::invalid_argument when a gain is outside its range or the limit is not > 0.
  HzdOutputLaw(const model::FiveLinkModel& believed, const gait::HzdGait& gait, HzdGains gains = {},
               double torque_limit = std::numeric_limits<double>::infinity());

  /// The law for the measured pinned-chain state x of the chain rooted at `stance`. No allocation.
  HzdCommand step(const model::ChainState& x, model::Leg stance) const;

  const gait::HzdGait& gait() const { return gait_; }
  const model::FiveLinkModel& model() const { return model_; }
  const HzdGains& gains() const { return gains_; }

 private:
  model::FiveLinkModel model_;
  gait::HzdGait gait_;
  HzdGains gains_;
  double torque_limit_;
  Eigen::Matrix<double, 5, 4> s14_;
};

}  // namespace fivelink::controllers
