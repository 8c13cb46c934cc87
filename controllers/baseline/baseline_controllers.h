#pragma once
/// Baseline controllers of the harness (references for the paper controllers):
///  - PassiveController: zero torque everywhere (a passive collapse the fall
///    detector must catch).
///  - PostureComputedTorque: joint-space computed torque holding a posture
///    θ_d with the pinned-chain model (seed 000 (2a) without λ):
///      τ_gen = D̂(θ)[K_p (θ_d − θ) − K_d θ̇] + Ĉ(θ,θ̇)θ̇ + Ĝ(θ),  τ_joint = S⁻¹ τ_gen
///    (S = model::jointTorqueMap(); the ankle row is the stance/leading
///    ankle). In double support the rear-foot contact force is not in the
///    model; the PD term absorbs it. D̂, Ĉ, Ĝ come from the believed model.
#include "controllers/controller.h"
#include "model/five_link_model.h"

namespace fivelink::controllers {

class PassiveController final : public Controller {
 public:
  explicit PassiveController(model::Leg stance) : stance_(stance) {}
  std::string name() const override { return "passive"; }
  model::Leg stance() const override { return stance_; }
  void reset(const Observation&) override {}
  void compute(const Observation&, double, model::Vec5& tau) override { tau.setZero(); }

 private:
  model::Leg stance_;
};

struct PostureGains {
  double kp = 400.0;  ///< 1/s², (0, 1e6]
  double kd = 40.0;   ///< 1/s, [0, 1e4]
};

class PostureComputedTorque final : public Controller {
 public:
  /// θ_d: the posture to hold (rad, absolute). `actuated_ankle` false zeroes
  /// the ankle torque (point-foot robots): then the law is applied through the
  /// four internal joints only, by least squares.
  PostureComputedTorque(const model::FiveLinkModel& believed, model::Leg stance,
                        const model::Vec5& theta_desired, PostureGains gains, bool actuated_ankle);
  std::string name() const override { return "posture_ct"; }
  model::Leg stance() const override { return stance_; }
  void reset(const Observation& obs) override;
  void compute(const Observation& obs, double dt, model::Vec5& tau_joint) override;
  /// e = θ_d − θ per link (quantity tracking_error).
  std::vector<SignalInfo> signals() const override;
  void signalValues(double* out) const override;

 private:
  model::FiveLinkModel model_;
  model::Leg stance_;
  model::Vec5 theta_d_;
  PostureGains gains_;
  bool actuated_ankle_;
  model::Mat5 S_inv_;
  Eigen::Matrix<double, 4, 5> internal_pinv_;
  model::Vec5 error_ = model::Vec5::Zero();
};

}  // namespace fivelink::controllers
