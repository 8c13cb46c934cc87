#pragma once
/// How a run stands. A session is kRunning from its construction until it
/// ends; every run ends with exactly one of the other statuses; a fall also
/// has a category (what the stop rules saw) for sweep histograms, and free
/// text with the time and the measured values.
#include <string>

namespace fivelink::harness {

enum class RunStatus {
  kRunning,    ///< not ended yet (a Session between construction and its end)
  kCompleted,  ///< reached stop.duration or stop.max_steps
  kFell,       ///< a stop rule fired (fall_category says which)
  kDiverged,   ///< the numbers blew up: MuJoCo warning (BADQACC, ...), non-finite state or torque
  kError,      ///< the run could not be set up or raised an exception
};

enum class FallCategory {
  kNone,
  kHipLow,          ///< hip below stop.min_hip_height above the lower foot
  kTorsoTilt,       ///< |θ3| beyond stop.max_torso_angle
  kNonFootContact,  ///< a geom other than a foot touches the ground
  kStanceLiftOff,   ///< the walking stance foot unloaded or rose (stop_rules.h)
};

const char* toString(RunStatus status);
const char* toString(FallCategory category);

}  // namespace fivelink::harness
