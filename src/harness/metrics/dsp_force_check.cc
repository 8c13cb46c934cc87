#include "harness/metrics/dsp_force_check.h"

#include <algorithm>
#include <cmath>

namespace fivelink::harness {

std::optional<std::array<int, 4>> DspForceCheck::findSignals(const std::vector<controllers::SignalInfo>& signals) {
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

void DspForceCheck::onControl(const ControlSample& c) {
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

ForceCheckResult DspForceCheck::result() const {
  ForceCheckResult r;
  r.max_N = max_diff_;
  r.steps_compared = hist_.count;
  r.rms_N = r.steps_compared > 0 ? std::sqrt(sum_sq_diff_ / static_cast<double>(r.steps_compared)) : 0.0;
  r.median_N = hist_.quantile(0.5);
  r.p99_N = hist_.quantile(0.99);
  r.steps_over_10N = hist_.over(10.0);
  r.steps_without_contact = without_contact_;
  return r;
}

}  // namespace fivelink::harness
