#include "harness/metrics/contact_metrics.h"

#include <algorithm>
#include <cmath>

namespace fivelink::harness {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

ContactMetrics::ContactMetrics(double weight, double settle_time, bool rolling_feet, double foot_radius)
    : weight_(weight), settle_time_(settle_time), foot_radius_(foot_radius), rolling_feet_(rolling_feet) {}

void ContactMetrics::onStart(const StepSample& initial) {
  for (int k = 0; k < 2; ++k) foot_y0_[k] = (*initial.foot_W)[k].y();
}

void ContactMetrics::onStep(const StepSample& s) {
  const auto& contacts = *s.contacts;
  const auto& foot_W = *s.foot_W;
  const model::Leg stance = s.stance;
  flags_.settled = s.t >= settle_time_;
  // Walking single support: the swing foot touches nothing. The weight
  // transfer with both feet down is not (before the detection the new foot
  // lands, after it the old stance foot, now the swing foot, leaves): there
  // a foot unloads by design (a rigid impact empties the old one at once).
  flags_.single_support = s.walking && !contacts[static_cast<int>(model::other(stance))].inContact();
  // Contact events: the number of contacts on a foot changed (a heel or toe
  // sphere entered or left MuJoCo's contact set). The steady metrics skip
  // kEventWindow after each, on both feet: a single-step dropout of a loaded
  // toe moves that foot's load to its heel for one step, and the rebound
  // shifts load between the feet for a few ms (measured on muwu_dsp_nominal).
  for (int k = 0; k < 2; ++k) {
    if (contacts[k].num_contacts != prev_num_contacts_[k]) last_contact_event_t_ = s.t;
    prev_num_contacts_[k] = contacts[k].num_contacts;
  }
  const bool steady = s.t - last_contact_event_t_ > kEventWindow;
  flags_.loaded = {false, false};
  for (int k = 0; k < 2 && flags_.settled; ++k) {
    const engine::FootContact& fc = contacts[k];
    const bool loaded = fc.inContact() && fc.contact_normal > kLoadedFraction * weight_;
    flags_.loaded[k] = loaded;
    const model::Leg leg = static_cast<model::Leg>(k);
    // Min normal force where a foot is expected on the ground: the stance
    // foot in single support when walking, both feet in double support.
    if (!s.walking || (leg == stance && flags_.single_support)) {
      const double fn = fc.inContact() ? fc.contact_normal : 0.0;
      min_normal_[k] = std::min(min_normal_[k], fn);
      if (steady) min_normal_steady_[k] = std::min(min_normal_steady_[k], fn);
    }
    if (loaded) {
      const double ratio = fc.frictionRatio();
      max_ratio_ = std::max(max_ratio_, ratio);
      if (steady) max_ratio_steady_ = std::max(max_ratio_steady_, ratio);
      if (flags_.single_support) max_ratio_ss_ = std::max(max_ratio_ss_, ratio);
      // Penetration (mm): MuJoCo's contact distance, or the Hunt-Crossley
      // gap; the mean over loaded steps approximates the static value.
      const double pen = 1e3 * std::max(0.0, -fc.min_distance);
      max_pen_mm_[k] = std::max(max_pen_mm_[k], pen);
      sum_pen_mm_[k] += pen;
      ++n_pen_[k];
    }
    // Slip of the ground contact point, not of the foot centre: a sphere foot
    // rolling through Δθ moves its centre by r·Δθ without sliding, so the
    // rolled distance is taken off (θ = the shank's world pitch, in the
    // stance chain θ1 for the stance leg and θ5 − π for the other one).
    double x = foot_W[k].x();
    if (rolling_feet_) {
      const double shank = leg == stance ? s.obs->state.theta(0) : s.obs->state.theta(4) - kPi;
      x -= foot_radius_ * shank;
    }
    if (loaded && !was_loaded_[k]) anchor_x_[k] = x;
    if (loaded) slip_mm_[k] = std::max(slip_mm_[k], 1e3 * std::abs(x - anchor_x_[k]));
    max_slip_mm_[k] = std::max(max_slip_mm_[k], slip_mm_[k]);
    was_loaded_[k] = loaded;
    // Double support: how far a foot tip rose above where it started (a
    // heel-off or tip-over breaks the double-support constraint, Mu & Wu
    // 2004 eq. (1)).
    if (!s.walking) lift_mm_[k] = std::max(lift_mm_[k], 1e3 * (foot_W[k].y() - foot_y0_[k]));
  }
}

void ContactMetrics::onTouchdown(const TouchdownEvent& e) { slip_mm_[static_cast<int>(e.new_stance)] = 0.0; }

ContactMetricsResult ContactMetrics::result() const {
  ContactMetricsResult r;
  // Per-foot minima; 0 for a foot that never had a sample (still at 1e300).
  for (int k = 0; k < 2; ++k) {
    r.min_normal_force[k] = min_normal_[k] > 1e299 ? 0.0 : min_normal_[k];
    r.min_normal_force_steady[k] = min_normal_steady_[k] > 1e299 ? 0.0 : min_normal_steady_[k];
    r.foot_slip_mm[k] = max_slip_mm_[k];
    r.foot_lift_mm[k] = lift_mm_[k];
    r.max_penetration_mm[k] = max_pen_mm_[k];
    r.mean_loaded_penetration_mm[k] = n_pen_[k] ? sum_pen_mm_[k] / n_pen_[k] : 0.0;
  }
  r.max_friction_ratio = max_ratio_;
  r.max_friction_ratio_steady = max_ratio_steady_;
  r.max_friction_ratio_single_support = max_ratio_ss_;
  return r;
}

}  // namespace fivelink::harness
