// The control-step hot path (state map, ctrl write, contact scan, mj_step)
// performs no C++ heap allocation (MuJoCo itself uses its preallocated stack).
#include <atomic>
#include <cstdlib>
#include <new>

#include "engine_fixture.h"

namespace {
std::atomic<long> g_news{0};
}  // namespace

void* operator new(std::size_t n) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fivelink::testing {
namespace {

class HotPathTest : public EngineTest {};

TEST_F(HotPathTest, ControlStepDoesNotAllocate) {
  for (const char* set : {"dehghani", "muwu2004"}) {
    engine::Plant plant = engine::Plant::fromNamed(set, "rigid");
    double sink = 0.0;
    const long before = g_news.load();
    for (int k = 0; k < 200; ++k) {
      const model::FloatingState s = plant.state(model::Leg::kLeft);
      const model::Vec5 tau = -5.0 * (s.theta - model::Vec5(0, 0, 0, M_PI, M_PI)) - 0.5 * s.dtheta;
      plant.setJointTorques(model::Leg::kLeft, model::Vec5(plant.hasAnkles() ? tau(0) : 0.0,
                                                          tau(1), tau(2), tau(3), tau(4)));
      plant.step();
      const auto feet = plant.footContacts();
      sink += feet[0].normalForce() + plant.footPosition(model::Leg::kRight).x() +
              (plant.nonFootGroundContact() ? 1.0 : 0.0);
    }
    EXPECT_EQ(g_news.load() - before, 0) << set;
    EXPECT_TRUE(std::isfinite(sink));
  }
}

}  // namespace
}  // namespace fivelink::testing
