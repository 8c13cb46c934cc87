#include "harness/core/run_status.h"

namespace fivelink::harness {

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::kRunning: return "running";
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kFell: return "fell";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kError: return "error";
  }
  return "error";
}

const char* toString(FallCategory category) {
  switch (category) {
    case FallCategory::kNone: return "";
    case FallCategory::kHipLow: return "hip_low";
    case FallCategory::kTorsoTilt: return "torso_tilt";
    case FallCategory::kNonFootContact: return "non_foot_contact";
    case FallCategory::kStanceLiftOff: return "stance_lift_off";
  }
  return "";
}

}  // namespace fivelink::harness
