#include "harness/metrics/stop_rules.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fivelink::harness {

StopRules::StopRules(const StopSpec& stop, const engine::Plant& plant, double settle_time)
    : stop_(stop), plant_(plant), weight_(plant.totalMass() * 9.81), settle_time_(settle_time) {}

void StopRules::onStep(const StepSample& s) {
  r_.min_hip_height = std::min(r_.min_hip_height, s.hip_height);
  r_.max_torso_deviation_rad = std::max(r_.max_torso_deviation_rad, std::abs(s.obs->state.theta(2)));
}

void StopRules::fall(FallCategory category, double t, const std::string& why) {
  r_.fell = r_.finished = true;
  r_.category = category;
  r_.detail = fmt::format("t = {:.3f} s: {}", t, why);
}

std::string StopRules::stanceLiftOff(const StepSample& s) {
  if (!s.walking) return "";
  const int st = static_cast<int>(s.stance);
  const engine::FootContact& c = (*s.contacts)[st];
  const double y = (*s.foot_W)[st].y();
  if (st != watched_) {  // the first sample, or a touchdown made the other foot the stance foot
    watched_ = st;
    lowest_y_ = y;
    unloaded_since_ = -1.0;
  }
  lowest_y_ = std::min(lowest_y_, y);
  const bool single_support = !(*s.contacts)[1 - st].inContact();
  if (!single_support || s.t < settle_time_) {
    unloaded_since_ = -1.0;
    return "";
  }
  const char* leg = st == 0 ? "left" : "right";
  const double fn = c.inContact() ? c.contact_normal : 0.0;
  const double rise = y - lowest_y_;
  if (!c.inContact() && rise > stop_.lift_off_height)
    return fmt::format("the stance foot ({}) lifted off: out of contact and {:.1f} mm above its lowest point, "
                       "beyond stop.lift_off_height = {} m",
                       leg, 1e3 * rise, stop_.lift_off_height);
  const double floor = stop_.lift_off_force * weight_;
  if (fn >= floor) {
    unloaded_since_ = -1.0;
    return "";
  }
  if (unloaded_since_ < 0.0) unloaded_since_ = s.t;
  // > lift_off_time with a half step's slack against rounding of the sampled times
  if (s.t - unloaded_since_ <= stop_.lift_off_time + 0.5 * plant_.timestep()) return "";
  return fmt::format("the stance foot ({}) lifted off: normal force {:.1f} N, below stop.lift_off_force = {} "
                     "of the weight ({:.1f} N) since t = {:.3f} s, longer than stop.lift_off_time = {} s",
                     leg, fn, stop_.lift_off_force, floor, unloaded_since_, stop_.lift_off_time);
}

bool StopRules::check(const StepSample& s, int touchdowns) {
  const double t = s.t;
  if (t >= stop_.duration - 0.5 * plant_.timestep()) r_.finished = true;
  if (stop_.max_steps > 0 && touchdowns >= stop_.max_steps) r_.finished = true;
  const double torso = s.obs->state.theta(2);
  const std::string lift_off = stanceLiftOff(s);
  if (s.hip_height < stop_.min_hip_height) {
    fall(FallCategory::kHipLow, t,
         fmt::format("hip {:.3f} m above the lower foot, below stop.min_hip_height = {} m", s.hip_height,
                     stop_.min_hip_height));
  } else if (std::abs(torso) > stop_.max_torso_angle) {
    fall(FallCategory::kTorsoTilt, t,
         fmt::format("torso at {:.3f} rad from upright, beyond stop.max_torso_angle = {} rad", torso,
                     stop_.max_torso_angle));
  } else if (int geom = -1; stop_.non_foot_contact && plant_.nonFootGroundContact(&geom)) {
    fall(FallCategory::kNonFootContact, t, fmt::format("geom '{}' touches the ground", plant_.geomName(geom)));
  } else if (!lift_off.empty()) {
    fall(FallCategory::kStanceLiftOff, t, lift_off);
  }
  return r_.finished;
}

}  // namespace fivelink::harness
