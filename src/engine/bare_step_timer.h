#pragma once
/// Timing of bare MuJoCo steps for `fivelink bench`: mj_step on a plant's
/// model and data with ctrl held, nothing else (no state map, controller,
/// contact read or metrics). The reference the harness step is compared to.
#include "engine/plant.h"

namespace fivelink::engine {

/// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID), ns: unaffected
/// by other processes preempting the thread on a shared machine.
double threadCpuNs();

/// Runs `steps` (>= 1) bare mj_steps on `plant` (its state advances; ctrl is
/// left as it is) and returns the thread CPU time per step, ns.
double timeBareSteps(Plant& plant, int steps);

}  // namespace fivelink::engine
