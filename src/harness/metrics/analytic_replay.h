#pragma once
/// The engine run's start replayed in the analytic hybrid simulation (seed
/// 002 §5: rigid instantaneous impacts, pinned stance foot, RK4) on the TRUE
/// plant model with the same time-scale tracker, and the per-step ζ0
/// difference between the engine and the replay. It runs after the engine
/// run, from the specification the walking controller's builder gives.
#include <memory>
#include <string>
#include <vector>

#include "controllers/walking/time_scale_replay.h"
#include "model/five_link_model.h"

namespace fivelink::harness {

/// The replay's specification: the evaluation fact law (40)'s builder adds
/// (controllers/walking/time_scale_replay.h).
using controllers::TimeScaleReplay;

struct ReplayResult {
  std::vector<double> zeta0_analytic;  ///< same layout as the engine's zeta0
  double max_rel = 0.0;                ///< max over compared steps of |ζ0_engine − ζ0_analytic| / |ζ0_analytic|
  int steps_compared = 0;
  std::string failure;                 ///< why the replay stopped early ("" if it did not)
};

ReplayResult replayAnalytic(const TimeScaleReplay& spec, const model::FiveLinkModel& truth,
                            const std::vector<double>& zeta0_engine);

}  // namespace fivelink::harness
