#include "harness/metrics/analytic_replay.h"

#include <algorithm>
#include <cmath>

#include "hybrid/analytic_hybrid_sim.h"

namespace fivelink::harness {

ReplayResult replayAnalytic(const TimeScaleReplay& spec, const model::FiveLinkModel& truth,
                            const std::vector<double>& zeta0_engine) {
  controllers::HybridSimOptions ho;
  ho.steps = spec.steps;
  ho.dt = 5e-4;
  const controllers::HybridSimResult sim =
      controllers::simulateHybrid(truth, *spec.tracker, spec.x0, spec.stance0, spec.phase0, ho);
  ReplayResult r;
  r.zeta0_analytic.push_back(sim.steps.empty() ? 0.0 : sim.steps.front().zeta_plus);
  r.zeta0_analytic.insert(r.zeta0_analytic.end(), sim.zeta_after.begin(), sim.zeta_after.end());
  const size_t m = std::min(r.zeta0_analytic.size(), zeta0_engine.size());
  for (size_t k = 1; k < m; ++k)
    r.max_rel = std::max(r.max_rel, std::abs(zeta0_engine[k] - r.zeta0_analytic[k]) / std::abs(r.zeta0_analytic[k]));
  r.steps_compared = m > 0 ? static_cast<int>(m - 1) : 0;
  if (!sim.ok) r.failure = sim.failure;
  return r;
}

}  // namespace fivelink::harness
