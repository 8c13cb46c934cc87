#pragma once
/// Ground-contact metrics of a run, measured from the engine's contact
/// forces: minimum normal force where a foot is expected on the ground,
/// friction ratio |F_t|/F_n of loaded feet (overall, steady, single
/// support), slip of the contact point, penetration, and the lift of a
/// double-support foot. The "_steady" variants skip kEventWindow after every
/// change of either foot's contact count.
#include <array>

#include "harness/core/step_observer.h"

namespace fivelink::harness {

struct ContactMetricsResult {
  std::array<double, 2> min_normal_force{};         ///< N per Leg; 0 if never sampled
  std::array<double, 2> min_normal_force_steady{};  ///< N per Leg
  double max_friction_ratio = 0.0;
  double max_friction_ratio_steady = 0.0;
  double max_friction_ratio_single_support = 0.0;   ///< walking only
  std::array<double, 2> foot_slip_mm{};             ///< largest slip of a loaded contact point, mm
  std::array<double, 2> foot_lift_mm{};             ///< double support: rise of a foot tip, mm
  std::array<double, 2> max_penetration_mm{};
  std::array<double, 2> mean_loaded_penetration_mm{};
};

/// Per-sample classification shared with the walking metrics.
struct ContactFlags {
  bool settled = false;         ///< t >= record.settle_time
  bool single_support = false;  ///< walking, and the swing foot touches nothing
  std::array<bool, 2> loaded{false, false};  ///< in contact with > 5 % of the weight (settled only)
};

class ContactMetrics final : public StepObserver {
 public:
  /// A foot is loaded above 5 % of the robot's weight: below that the ratio
  /// is dominated by touch-down/lift-off noise.
  static constexpr double kLoadedFraction = 0.05;
  static constexpr double kEventWindow = 5e-3;  ///< s after a contact make/break

  /// `weight` in N; `rolling_feet`: sphere feet on the shank (slip excludes
  /// rolling); `foot_radius` in m.
  ContactMetrics(double weight, double settle_time, bool rolling_feet, double foot_radius);
  void onStart(const StepSample& initial) override;
  void onStep(const StepSample& sample) override;
  void onTouchdown(const TouchdownEvent& event) override;

  const ContactFlags& flags() const { return flags_; }
  /// Slip of `leg`'s contact point since it was loaded (walking: since its touchdown), mm.
  double currentSlipMm(model::Leg leg) const { return slip_mm_[static_cast<int>(leg)]; }
  ContactMetricsResult result() const;

 private:
  double weight_, settle_time_, foot_radius_;
  bool rolling_feet_;
  ContactFlags flags_;
  std::array<double, 2> min_normal_{1e300, 1e300}, min_normal_steady_{1e300, 1e300};
  std::array<int, 2> prev_num_contacts_{0, 0};
  double last_contact_event_t_ = 0.0;
  double max_ratio_ = 0.0, max_ratio_steady_ = 0.0, max_ratio_ss_ = 0.0;
  std::array<double, 2> slip_mm_{0.0, 0.0}, max_slip_mm_{0.0, 0.0}, anchor_x_{0.0, 0.0};
  std::array<bool, 2> was_loaded_{false, false};
  std::array<double, 2> foot_y0_{0.0, 0.0}, lift_mm_{0.0, 0.0};
  std::array<double, 2> max_pen_mm_{0.0, 0.0}, sum_pen_mm_{0.0, 0.0};
  std::array<long, 2> n_pen_{0, 0};
};

}  // namespace fivelink::harness
