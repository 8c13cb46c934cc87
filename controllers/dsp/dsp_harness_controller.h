#pragma once
/// Adapter that runs any Mu & Wu 2004 double-support controller (the
/// sliding-mode law of §III and the two baselines, dsp_factory.h) through the
/// harness Controller interface.
///
/// The chain base is the LEADING foot (docs/conventions.md, "Double
/// support"); the reference p_d(t) is a gait::DspReference (the 0.1 s walking
/// DSP, the 3 s regulation, or a constant hold). Besides the torques it
/// exposes the task-space error, the sliding surfaces and the ground forces
/// its estimated model predicts by eq. (12b) for the torques it applies; the
/// harness compares those with the engine's (src/harness/metrics/dsp_force_check.cc).
#include <memory>

#include "controllers/controller.h"
#include "controllers/dsp/dsp_controller.h"
#include "controllers/dsp/dsp_factory.h"
#include "gait/dsp/dsp_reference.h"
#include "model/five_link_model.h"

namespace fivelink::controllers {

/// p_d constant (a stance held still).
class DspHoldReference final : public gait::DspReference {
 public:
  DspHoldReference(const Vec3& p, double L, double duration) : p_(p), L_(L), T_(duration) {}
  DspReferencePoint at(double) const override { return {p_, Vec3::Zero(), Vec3::Zero()}; }
  double duration() const override { return T_; }
  double footOffset() const override { return L_; }

 private:
  Vec3 p_;
  double L_, T_;
};

class DspHarnessController final : public Controller {
 public:
  /// `believed` is the estimated model φ̂; `leading` the chain-base leg.
  DspHarnessController(const model::FiveLinkModel& believed, model::Leg leading,
                       std::unique_ptr<gait::DspReference> reference, const std::string& kind,
                       const DspControllerConfig& config);
  std::string name() const override { return "dsp_" + kind_; }
  model::Leg stance() const override { return leading_; }
  void reset(const Observation& obs) override;
  void compute(const Observation& obs, double dt, model::Vec5& tau_joint) override;
  /// e = p − p_d (x_h, y_h, θ3), the surfaces s1..s3 and the eq. (12b)
  /// predicted foot forces (rear λ and leading foot, world x, z).
  std::vector<SignalInfo> signals() const override;
  void signalValues(double* out) const override;
  const gait::DspReference& reference() const { return *reference_; }
  const model::DspModel& estimatedModel() const { return estimated_; }

 private:
  model::FiveLinkModel believed_;
  model::Leg leading_;
  std::unique_ptr<gait::DspReference> reference_;
  std::string kind_;
  model::DspModel estimated_;
  std::unique_ptr<DspController> controller_;
  DspControllerState state_;
  DspControlOutput last_;
  model::Vec2 pred_lead_ = model::Vec2::Zero(), pred_rear_ = model::Vec2::Zero();
};

}  // namespace fivelink::controllers
