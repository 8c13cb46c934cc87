#pragma once
/// Analytic hybrid simulation of the pinned-foot five-link biped under the
/// time-scale tracker (seed 002 §5, rigid contact): the loop of
/// pinned_hybrid_loop.h with ṡ' = s̈ (seed 002 eq. 40) integrated alongside
/// the chain, the tracker evaluated at every RK4 stage (continuous-time law)
/// and reset at every impact (TimeScaleTracker::resetAtImpact).
#include "hybrid/pinned_hybrid_loop.h"
#include "controllers/walking/time_scale_tracker.h"

namespace fivelink::controllers {

using HybridSimOptions = PinnedSimOptions;

using HybridStep = PinnedStep;       ///< max_abs_error: max |q_d(s) − θ| (rad)
using HybridSimResult = PinnedRun;

/// Simulates from pinned-chain state x0 (stance leg `stance0`, foot at the
/// world origin) and controller state cs0. `plant` is the true model; the
/// tracker carries its own believed model.
HybridSimResult simulateHybrid(const model::FiveLinkModel& plant, const TimeScaleTracker& tracker,
                               const model::ChainState& x0, model::Leg stance0,
                               const TimeScaleState& cs0, const HybridSimOptions& options = {});

}  // namespace fivelink::controllers
