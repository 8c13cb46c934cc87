#pragma once
/// Adapter that runs any DSP controller of issue 5 (seed 000 §III and the two
/// baselines, dsp_factory.h) through the harness Controller interface.
///
/// The chain base is the LEADING foot (SEED-NOTES.md); the reference p_d(t)
/// is a gait::DspReference (the 0.1 s walking DSP, the 3 s regulation, or a
/// constant hold). Besides the tracking metrics of issue 5 §4 it compares the
/// predicted ground forces of (12b) (the estimated model's λ for the rear
/// foot and the leading-foot force from the total momentum balance) with the
/// engine's contact forces (issue 5 §5).
#include <memory>

#include "controllers/controller.h"
#include "controllers/dsp_controller.h"
#include "controllers/dsp_factory.h"
#include "controllers/force_histogram.h"
#include "gait/dsp_reference.h"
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
  void traceNames(std::vector<std::string>& names) const override;
  void traceValues(double* out) const override;
  void metrics(nlohmann::json& out) const override;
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
  model::Vec2 meas_lead_ = model::Vec2::Zero(), meas_rear_ = model::Vec2::Zero();
  Vec3 max_abs_e_ = Vec3::Zero(), sum_sq_e_ = Vec3::Zero();
  Vec5 prev_tau_ = Vec5::Zero();
  double tv_ = 0.0, t_first_ = 0.0, t_last_ = 0.0;
  double max_force_diff_ = 0.0, sum_sq_force_diff_ = 0.0;
  ForceHistogram force_diff_hist_;
  long force_steps_without_contact_ = 0;
  long n_ = 0;
};

}  // namespace fivelink::controllers
