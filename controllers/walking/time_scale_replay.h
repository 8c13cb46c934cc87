#pragma once
/// The evaluation fact a time-scale walking controller's builder (law (40))
/// adds for the harness (controllers/evaluation_facts.h): what the harness
/// needs to replay the run's start in the analytic hybrid simulation (seed
/// 002 §5, harness/metrics/analytic_replay.h) with a copy of the same
/// tracker, eq. (40). The builder adds it only when the replay is asked for
/// (controller.options.analytic_steps > 0).
#include <memory>

#include "controllers/walking/time_scale_tracker.h"
#include "model/types.h"

namespace fivelink::controllers {

struct TimeScaleReplay {
  std::shared_ptr<const TimeScaleTracker> tracker;  ///< a copy of the controller's law
  model::ChainState x0;                             ///< pinned-chain start (absolute angles)
  model::Leg stance0 = model::Leg::kLeft;
  TimeScaleState phase0;
  int steps = 0;  ///< steps to replay: controller.options.analytic_steps, >= 1
};

}  // namespace fivelink::controllers
