// A user's own observer in one file, the worked example of docs/extending.md
// ("Writing an observer"): the highest hip of a walking run, when it was
// reached, and the engine steps and touchdowns seen. Registered without
// FIVELINK_BUILTIN_OBSERVER, so it joins every run it applies to but stays out
// of the generated docs and the tests' lists of built-ins.
#include <cstdint>
#include <memory>

#include "harness/metrics/observer_registry.h"

namespace fivelink::harness {
namespace {

class PeakHipHeight final : public RegisteredObserver {
 public:
  void onStart(const StepSample& initial) override { see(initial); }
  void onStep(const StepSample& sample) override {
    see(sample);
    ++steps_;
  }
  void onTouchdown(const TouchdownEvent&) override { ++touchdowns_; }
  void summarize(ObserverBlock& block) const override {
    block.add("max_m", max_m_).add("t_s", t_s_).add("steps_seen", steps_).add("touchdowns", touchdowns_);
  }

 private:
  void see(const StepSample& s) {  // no allocation: two numbers
    if (s.obs->p_W_hip.y() > max_m_) {
      max_m_ = s.obs->p_W_hip.y();
      t_s_ = s.t;
    }
  }
  double max_m_ = -1e300, t_s_ = 0.0;
  int64_t steps_ = 0, touchdowns_ = 0;
};

// The observer applies to walking runs only.
std::unique_ptr<RegisteredObserver> makePeakHipHeight(const ObserverInputs& in) {
  if (!in.walking) return nullptr;
  return std::make_unique<PeakHipHeight>();
}

FIVELINK_REGISTER_OBSERVER("peak_hip_height", "walking: the highest hip, when, and the steps and touchdowns seen",
                           kStepSamples | kTouchdownEvents, makePeakHipHeight,
                           {"max_m", "m", "highest world height of the hip (torso root), start included"},
                           {"t_s", "s", "when the hip was highest"},
                           {"steps_seen", "", "engine steps observed"},
                           {"touchdowns", "", "touchdowns observed"});

}  // namespace
}  // namespace fivelink::harness
