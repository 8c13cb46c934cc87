#pragma once
/// Joint-space baseline for the DSP (not in seed 000): feed-forward inverse
/// dynamics along the reference plus decentralised PD on the five actuated
/// joints, tracking the joint angles implied by p_d.
///
///   θ_d = IK̂(p_d) (3)+(1) (hip lowered to 98 % leg reach if the estimated
///          legs are too short: DspModel::inverseKinematicsClamped),  θ̇_d = [R̂; Ĵ]⁻¹[ṗ_d; 0] (8),
///   T_ff = Ĉ⁻(θ_d) (p̈_d − B̂(θ_d, θ̇_d) ṗ_d) + Ĥ(θ_d, θ̇_d)       (16) at the reference
///   τ_joint = S⁻¹ T_ff + K_p Sᵀ(θ_d − θ) + K_d Sᵀ(θ̇_d − θ̇)
/// Sᵀ maps absolute-angle errors to engine joint-angle errors (q̇ = Sᵀ θ̇,
/// virtual work with T = S τ). Everything on the estimated model, so a
/// dimension error makes θ_d inconsistent with the true constraint and the
/// PD fights it — that is the point of the comparison.
#include "controllers/dsp/dsp_controller.h"
#include "controllers/dsp/dsp_load_sharing.h"

namespace fivelink::controllers {

struct DspJointPdGains {
  Vec5 kp{2000, 2000, 2000, 2000, 2000};  ///< N·m/rad, [0, 1e6]
  Vec5 kd{100, 100, 100, 100, 100};       ///< N·m·s/rad, [0, 1e5]
  bool feedforward = true;                ///< include T_ff
  DspLoadSharing load_sharing;            ///< applied to T_ff at the reference
  void validate() const;
};

class DspJointPdController final : public DspController {
 public:
  DspJointPdController(const model::DspModel& estimated, const DspJointPdGains& gains);
  std::string name() const override { return "joint_pd"; }
  DspControlOutput compute(const DspMeasurement& m, const DspReferencePoint& r, double dt,
                           DspControllerState& state) const override;

 private:
  /// θ_d, θ̇_d and S⁻¹ T_ff of the last reference point: a held reference
  /// (reference = "hold") repeats the same point every step, and the
  /// feed-forward is a function of it alone, so it is computed once.
  struct Feedforward {
    bool valid = false;
    Vec3 p, dp, ddp;
    Vec5 th_d, dth_d, tau_ff;
  };
  const Feedforward& feedforward(const DspReferencePoint& r) const;

  model::DspModel model_;
  DspJointPdGains gains_;
  Mat5 S_, Sinv_;
  mutable Feedforward ff_;
};

}  // namespace fivelink::controllers
