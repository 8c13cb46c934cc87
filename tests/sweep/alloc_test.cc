// No heap allocation in the harness control step: global operator
// new/delete are replaced in this executable to count allocations while
// Session::step() runs the baseline controllers on both plants.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "harness/run/session.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};

void* countedAlloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return countedAlloc(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return countedAlloc(n); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace fivelink::harness {
namespace {

struct Count {
  long steps = 0;        ///< steps that continued the run
  long allocations = 0;  ///< allocations during those steps
};

/// Runs up to n steps; counts allocations of every step that keeps the run
/// going (the final step of a run may allocate its fall/stop message).
Count countSteps(Session& session, int n) {
  Count c;
  for (int i = 0; i < n; ++i) {
    const long before = g_allocations.load();
    g_counting = true;
    const bool more = session.step();
    g_counting = false;
    if (!more) break;
    ++c.steps;
    c.allocations += g_allocations.load() - before;
  }
  return c;
}

TEST(AllocTest, CounterSeesAllocations) {
  // The counter works: a vector growing inside the window is counted.
  const long before = g_allocations.load();
  g_counting = true;
  std::vector<double>* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_EQ(g_allocations.load() - before, 2);
}

class HarnessStepAllocations : public ::testing::TestWithParam<const char*> {};

TEST_P(HarnessStepAllocations, NoneInTheControlStep) {
  const Scenario s = loadScenario(std::string(FIVELINK_TEST_SOURCE_DIR) + "/" + GetParam());
  const long before = g_allocations.load();
  g_counting = true;
  Session session(s, /*record_trace=*/true, /*record_snapshots=*/false);
  g_counting = false;
  // The replacement reaches the harness library: building a session allocates.
  EXPECT_GT(g_allocations.load() - before, 10);
  const Count c = countSteps(session, 2000);  // 0.5 s at dt = 0.25 ms, 200 trace rows
  // The counted window must be a real one; a run that ends at once tests nothing.
  EXPECT_GE(c.steps, 100) << s.name << " ended after " << c.steps << " steps";
  EXPECT_EQ(c.allocations, 0) << "over " << c.steps << " harness steps of " << s.name;
}

INSTANTIATE_TEST_SUITE_P(Baselines, HarnessStepAllocations,
                         ::testing::Values("scenarios/baseline_muwu_stand.toml",
                                           "bench/scenarios/dehghani_stand.toml",
                                           "scenarios/baseline_dehghani_collapse.toml"));

// Law (40) walking: 20 000 steps (5 s at 0.25 ms, 10 s at 0.5 ms) cross
// touchdowns (relabelling, ṡ reset, step records reserved up front), the
// Hunt-Crossley ground and the late-touchdown continuation of the down-step,
// with the trace and the stick/frame snapshots on.
class WalkingStepAllocations : public ::testing::TestWithParam<const char*> {};

TEST_P(WalkingStepAllocations, NoneAcrossTouchdowns) {
  const Scenario s = loadScenario(std::string(FIVELINK_TEST_SOURCE_DIR) + "/" + GetParam());
  Session session(s, /*record_trace=*/true, /*record_snapshots=*/true);
  const Count c = countSteps(session, 20000);
  const int touchdowns = session.touchdowns();
  EXPECT_GE(touchdowns, 5) << s.name << ": the window must cross touchdowns";
  EXPECT_EQ(c.allocations, 0) << "over " << c.steps << " harness steps and " << touchdowns
                              << " touchdowns of " << s.name;
}

INSTANTIATE_TEST_SUITE_P(Walking, WalkingStepAllocations,
                         ::testing::Values("scenarios/dehghani_nominal.toml",
                                           "scenarios/dehghani_hunt_crossley.toml",
                                           "scenarios/dehghani_stairdown20.toml",
                                           "scenarios/dehghani_soft_native.toml",
                                           "scenarios/dehghani_sensor_realistic.toml",
                                           "scenarios/dehghani_push.toml",
                                           "scenarios/dehghani_rough.toml"));

}  // namespace
}  // namespace fivelink::harness
