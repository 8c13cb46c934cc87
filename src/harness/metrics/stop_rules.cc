#include "harness/metrics/stop_rules.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fivelink::harness {

void StopRules::onStep(const StepSample& s) {
  r_.min_hip_height = std::min(r_.min_hip_height, s.hip_height);
  r_.max_torso_deviation_rad = std::max(r_.max_torso_deviation_rad, std::abs(s.obs->state.theta(2)));
}

void StopRules::fall(FallCategory category, double t, const std::string& why) {
  r_.fell = r_.finished = true;
  r_.category = category;
  r_.detail = fmt::format("t = {:.3f} s: {}", t, why);
}

bool StopRules::check(const StepSample& s, int touchdowns) {
  const double t = s.t;
  if (t >= stop_.duration - 0.5 * plant_.timestep()) r_.finished = true;
  if (stop_.max_steps > 0 && touchdowns >= stop_.max_steps) r_.finished = true;
  const double torso = s.obs->state.theta(2);
  if (s.hip_height < stop_.min_hip_height) {
    fall(FallCategory::kHipLow, t,
         fmt::format("hip {:.3f} m above the lower foot, below stop.min_hip_height = {} m", s.hip_height,
                     stop_.min_hip_height));
  } else if (std::abs(torso) > stop_.max_torso_angle) {
    fall(FallCategory::kTorsoTilt, t,
         fmt::format("torso at {:.3f} rad from upright, beyond stop.max_torso_angle = {} rad", torso,
                     stop_.max_torso_angle));
  } else if (stop_.non_foot_contact) {
    int geom = -1;
    if (plant_.nonFootGroundContact(&geom))
      fall(FallCategory::kNonFootContact, t, fmt::format("geom '{}' touches the ground", plant_.geomName(geom)));
  }
  return r_.finished;
}

}  // namespace fivelink::harness
