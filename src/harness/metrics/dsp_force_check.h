#pragma once
/// Engine ground forces against the double-support model's prediction (Mu &
/// Wu 2004 eq. (12b): the estimated model's λ for the rear foot, and the
/// leading-foot force from the total momentum balance). The controller
/// exposes its prediction for the torques it applies as
/// predicted_ground_force signals; the engine reports the forces of those
/// torques one control step later, so step k's contact forces are compared
/// with step k−1's prediction. A step where MuJoCo has no contact on a foot
/// (the first one, feet placed at zero penetration) is counted, not compared.
#include <array>
#include <optional>
#include <vector>

#include "controllers/force_histogram.h"
#include "harness/core/step_observer.h"

namespace fivelink::harness {

struct ForceCheckResult {
  double max_N = 0.0, rms_N = 0.0, median_N = 0.0, p99_N = 0.0;
  long steps_over_10N = 0, steps_compared = 0, steps_without_contact = 0;
};

class DspForceCheck final : public StepObserver {
 public:
  /// The signal indices of the predicted forces (x, z of the leading and the
  /// rear foot), or nullopt when the controller predicts none.
  static std::optional<std::array<int, 4>> findSignals(const std::vector<controllers::SignalInfo>& signals);
  explicit DspForceCheck(const std::array<int, 4>& lead_x_z_rear_x_z) : idx_(lead_x_z_rear_x_z) {}
  void onControl(const ControlSample& sample) override;
  ForceCheckResult result() const;

 private:
  std::array<int, 4> idx_;
  model::Vec2 pred_lead_ = model::Vec2::Zero(), pred_rear_ = model::Vec2::Zero();
  double max_diff_ = 0.0, sum_sq_diff_ = 0.0;
  controllers::ForceHistogram hist_;
  long without_contact_ = 0, n_ = 0;
};

}  // namespace fivelink::harness
