#pragma once
/// The stop rules of a run ([stop] keys): the duration and step limits, and
/// the fall detectors (hip below stop.min_hip_height above the lower foot,
/// torso beyond stop.max_torso_angle, a non-foot geom on the ground). Also
/// keeps the extremes they watch (lowest hip, largest torso deviation).
#include <string>

#include "harness/config/scenario.h"
#include "harness/core/run_status.h"
#include "harness/core/step_observer.h"

namespace fivelink::harness {

struct StopResult {
  bool finished = false;
  bool fell = false;
  FallCategory category = FallCategory::kNone;
  std::string detail;             ///< "t = 0.412 s: hip 0.231 m above the lower foot, ..."
  double min_hip_height = 1e300;  ///< m
  double max_torso_deviation_rad = 0.0;
};

class StopRules final : public StepObserver {
 public:
  StopRules(const StopSpec& stop, const engine::Plant& plant) : stop_(stop), plant_(plant) {}
  void onStep(const StepSample& sample) override;
  /// After the step's touchdown handling: ends the run when a limit or a
  /// fall rule is met. Returns true once finished.
  bool check(const StepSample& sample, int touchdowns);
  const StopResult& result() const { return r_; }

 private:
  void fall(FallCategory category, double t, const std::string& why);
  const StopSpec& stop_;
  const engine::Plant& plant_;
  StopResult r_;
};

}  // namespace fivelink::harness
