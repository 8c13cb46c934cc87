#pragma once
/// The signals of a controller that tracks a gait's q_d(s): the phase s and
/// its rate, the tracking error e = q_d(s) − θ and the reference q_d(s) per
/// link (seed 002 Fig. 2 draws q_d next to θ).
#include <string>
#include <vector>

#include "controllers/controller.h"

namespace fivelink::controllers {

/// s, sdot, err_theta1..5, ref_theta1..5; `phase_meaning` describes s.
inline std::vector<SignalInfo> phaseTrackingSignals(const std::string& phase_meaning) {
  std::vector<SignalInfo> out{{"s", "1", "phase", phase_meaning, 0, "", "", ""},
                              {"sdot", "1/s", "phase_rate", "ds/dt", 0, "", "", ""}};
  for (int i = 1; i <= 5; ++i)
    out.push_back({"err_theta" + std::to_string(i), "rad", "tracking_error",
                   "e = q_d(s) - theta of link " + std::to_string(i), i, "", "", ""});
  for (int i = 1; i <= 5; ++i)
    out.push_back({"ref_theta" + std::to_string(i), "rad", "reference_angle", "q_d(s) of link " + std::to_string(i),
                   i, "", "", ""});
  return out;
}

}  // namespace fivelink::controllers
