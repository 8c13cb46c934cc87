#include "engine/bare_step_timer.h"

#include <time.h>

#include <mujoco/mujoco.h>

namespace fivelink::engine {

double threadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

double timeBareSteps(Plant& plant, int steps) {
  mjModel* m = plant.mutableModel();
  mjData* d = plant.mutableData();
  const double t0 = threadCpuNs();
  for (int i = 0; i < steps; ++i) mj_step(m, d);
  return (threadCpuNs() - t0) / steps;
}

}  // namespace fivelink::engine
