// The double-support force check, a registered observer: engine ground
// forces against the double-support model's prediction (Mu & Wu 2004 eq.
// (12b): the estimated model's λ for the rear foot, and the leading-foot
// force from the total momentum balance). The controller exposes its
// prediction for the torques it applies as predicted_ground_force signals;
// the engine reports the forces of those torques one control step later, so
// step k's contact forces are compared with step k−1's prediction. A step
// where MuJoCo has no contact on a foot (the first one, feet placed at zero
// penetration) is counted, not compared. It applies to a run whose
// controller predicts the forces of both feet.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "controllers/dsp/force_histogram.h"
#include "harness/metrics/observer_registry.h"

namespace fivelink::harness {
namespace {

/// The signal indices of the predicted forces (x, z of the leading and the
/// rear foot), or nullopt when the controller predicts none.
std::optional<std::array<int, 4>> findSignals(const std::vector<controllers::SignalInfo>& signals) {
  std::array<int, 4> idx{-1, -1, -1, -1};
  for (size_t i = 0; i < signals.size(); ++i) {
    const controllers::SignalInfo& s = signals[i];
    if (s.quantity != "predicted_ground_force") continue;
    const int foot = s.foot == "lead" ? 0 : s.foot == "rear" ? 1 : -1;
    const int axis = s.axis == "x" ? 0 : s.axis == "z" ? 1 : -1;
    if (foot >= 0 && axis >= 0) idx[2 * foot + axis] = static_cast<int>(i);
  }
  for (int i : idx)
    if (i < 0) return std::nullopt;
  return idx;
}

class DspForceCheck final : public RegisteredObserver {
 public:
  explicit DspForceCheck(const std::array<int, 4>& lead_x_z_rear_x_z) : idx_(lead_x_z_rear_x_z) {}

  void onControl(const ControlSample& c) override {
    const controllers::Observation& obs = *c.obs;
    const int lead = static_cast<int>(obs.state.stance), rear = 1 - lead;
    if (n_ > 0) {
      if (obs.foot_contact[lead] && obs.foot_contact[rear]) {
        const double diff =
            std::max((obs.foot_force_W[lead] - pred_lead_).norm(), (obs.foot_force_W[rear] - pred_rear_).norm());
        max_diff_ = std::max(max_diff_, diff);
        sum_sq_diff_ += diff * diff;
        hist_.add(diff);
      } else {
        ++without_contact_;
      }
    }
    pred_lead_ = model::Vec2(c.signals[idx_[0]], c.signals[idx_[1]]);
    pred_rear_ = model::Vec2(c.signals[idx_[2]], c.signals[idx_[3]]);
    ++n_;
  }

  void summarize(ObserverBlock& b) const override {
    const int64_t compared = hist_.count;
    b.add("max_N", max_diff_)
        .add("rms_N", compared > 0 ? std::sqrt(sum_sq_diff_ / static_cast<double>(compared)) : 0.0)
        .add("median_N", hist_.quantile(0.5))
        .add("p99_N", hist_.quantile(0.99))
        .add("steps_over_10N", static_cast<int64_t>(hist_.over(10.0)))
        .add("steps_compared", compared)
        .add("steps_without_contact", static_cast<int64_t>(without_contact_));
  }

 private:
  std::array<int, 4> idx_;
  model::Vec2 pred_lead_ = model::Vec2::Zero(), pred_rear_ = model::Vec2::Zero();
  double max_diff_ = 0.0, sum_sq_diff_ = 0.0;
  controllers::ForceHistogram hist_;
  long without_contact_ = 0, n_ = 0;
};

std::unique_ptr<RegisteredObserver> makeForceCheck(const ObserverInputs& in) {
  const auto idx = findSignals(in.signals);
  if (!idx) return nullptr;
  return std::make_unique<DspForceCheck>(*idx);
}

FIVELINK_REGISTER_OBSERVER(
    "force_engine_vs_analytic", "double support: the engine's ground forces against Mu & Wu 2004 eq. (12b)",
    kControlSamples, makeForceCheck,
    {"", "N",
     "per control step, max over the feet of |F_engine - F_(12b)| (Mu & Wu 2004 eq. (12b)): max_N, rms_N, "
     "median_N, p99_N (0.25 N bins), steps_over_10N, steps_compared, steps_without_contact"});

}  // namespace
}  // namespace fivelink::harness
