#pragma once
/// The stop rules of a run ([stop] keys): the duration and step limits, and
/// the fall detectors (hip below stop.min_hip_height above the lower foot,
/// torso beyond stop.max_torso_angle, a non-foot geom on the ground, and,
/// when walking, a stance-foot lift-off). Also keeps the extremes they watch
/// (lowest hip, largest torso deviation).
///
/// Stance-foot lift-off (walking runs, single support only: the swing foot
/// touches nothing, so the double-support weight transfer around a
/// touchdown is never judged): the stance foot's normal force stays below
/// stop.lift_off_force × the robot's weight m·g for longer than
/// stop.lift_off_time, or the foot, out of contact, rises more than
/// stop.lift_off_height above its lowest point since it became the stance
/// foot. A walking controller assumes a pinned stance foot (seed 002 §2,
/// the stance chain's base); once the foot is off the ground that model is
/// wrong and the law's torques grow without bound (the input-output law
/// reaches kN·m within 10 ms), so the run ends here, naming the foot, the
/// time and the force, before that blow-up. docs/scenarios.md "Stop rules"
/// gives the defaults' justification.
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
  /// `settle_time` (record.settle_time, s): the lift-off rule ignores the
  /// transient of feet placed at zero penetration at t = 0.
  StopRules(const StopSpec& stop, const engine::Plant& plant, double settle_time);
  void onStep(const StepSample& sample) override;
  /// After the step's touchdown handling: ends the run when a limit or a
  /// fall rule is met. Returns true once finished.
  bool check(const StepSample& sample, int touchdowns);
  const StopResult& result() const { return r_; }

 private:
  void fall(FallCategory category, double t, const std::string& why);
  /// The lift-off rule on the stance foot of `s` (after the touchdown
  /// handling); "" or the reason of the fall.
  std::string stanceLiftOff(const StepSample& s);
  const StopSpec& stop_;
  const engine::Plant& plant_;
  double weight_;       ///< m·g, N
  double settle_time_;  ///< s
  StopResult r_;
  // the lift-off watch of the current stance foot
  int watched_ = -1;           ///< Leg index, -1 before the first sample
  double lowest_y_ = 0.0;      ///< m, its lowest height since it became the stance foot
  double unloaded_since_ = -1.0;  ///< s, start of the current stretch below the floor; -1 = loaded
};

}  // namespace fivelink::harness
