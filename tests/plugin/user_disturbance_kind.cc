// kind = "steady_force": a constant horizontal force on the torso's centre of
// mass from a start time on (a steady wind), in one file of its own as a user
// writes one (no FIVELINK_BUILTIN_DISTURBANCE). Linked into the extra-type
// test build only; docs/extending.md ("Writing a disturbance kind") walks
// through this file.
#include <fmt/format.h>

#include "engine/plant.h"
#include "harness/disturbance/disturbance_registry.h"

namespace fivelink::harness {
namespace {

class SteadyForce final : public Disturbance {
 public:
  explicit SteadyForce(const DisturbanceSpec& s)
      : Disturbance(s), force_x_(s.number("force_x")), start_(s.number("start")) {}

  /// Before each engine step [t, t + dt): on from the step whose midpoint is
  /// past `start`, held in xfrc_applied (set again only when it changes).
  void applyForces(engine::Plant& plant, const GaitClock&, double t, double dt) override {
    const bool on = t + 0.5 * dt >= start_;
    if (on != on_) plant.setExternalForce(engine::Link::kTorso, model::Vec2(on ? force_x_ : 0.0, 0.0));
    on_ = on;
    if (on) {
      impulse_x_ += force_x_ * dt;
      ++steps_;
    }
  }

  /// summary.json "disturbances": the keys (Disturbance::record) and what it applied.
  DisturbanceRecord record() const override {
    DisturbanceRecord r = Disturbance::record();
    r.applied = {{"engine_steps_applied", static_cast<double>(steps_)}, {"impulse_x_Ns", impulse_x_}};
    return r;
  }

 private:
  double force_x_, start_;
  double impulse_x_ = 0.0;
  long steps_ = 0;
  bool on_ = false;
};

DisturbanceKind steadyForceKind() {
  return DisturbanceKind{
      .kind = "steady_force",
      .family = "push",
      .summary = "a constant horizontal force on the torso from a time on",
      .meaning = "a constant horizontal force `force_x` on the torso at its centre of mass, through "
                 "xfrc_applied, from `start` to the end of the run",
      .keys = {numberKey("force_x", -500.0, 500.0, "N", "the force, world x (> 0 forward)", 20.0),
               numberKey("start", 0.0, 600.0, "s", "when it starts", 0.0)},
      .rules = [](DisturbanceSpec& d) {
        requireRule(d.number("force_x") != 0.0, fmt::format("{} = 0 is no force", d.whereOf("force_x")));
      },
      // The leaves record() writes: summary.json refuses any other.
      .applied = {{"engine_steps_applied", "", "engine steps the force acted on"},
                  {"impulse_x_Ns", "N·s", "the force's impulse, sum of F dt, world x"}}};
}

}  // namespace

FIVELINK_REGISTER_DISTURBANCE(SteadyForce, steadyForceKind());

}  // namespace fivelink::harness
