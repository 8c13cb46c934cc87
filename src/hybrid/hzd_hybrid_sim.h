#pragma once
/// Analytic hybrid simulation of the pinned-foot five-link biped under the HZD
/// output law (hzd_output_law.h), rigid contact: the loop of
/// pinned_hybrid_loop.h with the law evaluated at every RK4 stage and its
/// phase s(q) deciding a touchdown. The law has no state of its own, so
/// nothing is reset at impact.
#include "controllers/walking/hzd_output_law.h"
#include "hybrid/pinned_hybrid_loop.h"

namespace fivelink::controllers {

using HzdSimOptions = PinnedSimOptions;

using HzdSimStep = PinnedStep;  ///< zeta_plus, zeta_minus: σ⁺, σ⁻; max_abs_error: max ‖y‖∞ (rad)
using HzdSimResult = PinnedRun;

/// From pinned-chain state x0 (stance leg `stance0`, foot at the origin).
/// `plant` is the true model; the law carries its believed one.
HzdSimResult simulateHzd(const model::FiveLinkModel& plant, const HzdOutputLaw& law, const model::ChainState& x0,
                         model::Leg stance0, const HzdSimOptions& options = {});

}  // namespace fivelink::controllers
