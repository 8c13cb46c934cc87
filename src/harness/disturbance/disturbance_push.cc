// kind = "push": a force on one body at its centre of mass, for a duration,
// through engine::Plant::setExternalForce (xfrc_applied): its keys, their
// rules, the run-time class and its registration.
#include <cmath>

#include <fmt/format.h>

#include "harness/disturbance/disturbance_registry.h"

namespace fivelink::harness {
namespace {

constexpr double kDegree = M_PI / 180.0;

class Push final : public Disturbance {
 public:
  explicit Push(const DisturbanceSpec& s) : Disturbance(s) {
    const double a = s.number("direction_deg") * kDegree;
    force_ = s.number("magnitude") * model::Vec2(std::cos(a), std::sin(a));
    duration_ = s.number("duration");
    if (s.has("start")) start_ = s.number("start");
    if (s.has("after_touchdown")) after_ = static_cast<int>(s.integer("after_touchdown"));
    body_ = s.text("body");
  }

  void applyForces(engine::Plant& plant, const GaitClock& clock, double t, double dt) override {
    if (start_ < 0.0 && after_ > 0 && clock.count() >= after_) {
      const double t_k = clock.lastTouchdown();
      start_ = spec().has("phase") ? t_k + spec().number("phase") * (t_k - clock.previousTouchdown())
                                   : t_k + spec().number("delay");
    }
    // Active on the engine steps whose midpoint lies in [start, start + duration).
    const double mid = t + 0.5 * dt;
    const bool active = start_ >= 0.0 && mid >= start_ && mid < start_ + duration_;
    if (active && !started_) {
      started_ = true;
      started_at_ = t;
      link_ = resolveLink(clock.stance());
    }
    const model::Vec2 f = active ? force_ : model::Vec2::Zero();
    if (started_ && f != current_) plant.setExternalForce(link_, f);
    current_ = f;
    if (active) {
      impulse_ += f * dt;
      ++steps_;
    }
  }

  std::vector<TraceColumn> traceColumns() const override {
    TraceColumn x{.name = "push_" + spec().name + "_fx", .unit = "N", .quantity = "push_force",
                  .meaning = "force of push '" + spec().name + "' on its body over the step, world x"};
    x.axis = "x";
    TraceColumn z = x;
    z.name = "push_" + spec().name + "_fz";
    z.meaning = "force of push '" + spec().name + "' on its body over the step, world z";
    z.axis = "z";
    return {x, z};
  }
  void traceValues(double* out) const override {
    out[0] = current_.x();
    out[1] = current_.y();
  }

  DisturbanceRecord record() const override {
    DisturbanceRecord r = Disturbance::record();
    r.applied = {{"started_at_s", started_ ? started_at_ : -1.0},
                 {"engine_steps_applied", static_cast<double>(steps_)},
                 {"impulse_x_Ns", impulse_.x()},
                 {"impulse_z_Ns", impulse_.y()},
                 {"body_link", started_ ? static_cast<double>(static_cast<int>(link_)) : -1.0}};
    return r;
  }

 private:
  engine::Link resolveLink(model::Leg stance) const {
    const bool left_stance = stance == model::Leg::kLeft;
    if (body_ == "left_thigh") return engine::Link::kLeftThigh;
    if (body_ == "left_shank") return engine::Link::kLeftShank;
    if (body_ == "right_thigh") return engine::Link::kRightThigh;
    if (body_ == "right_shank") return engine::Link::kRightShank;
    if (body_ == "stance_shank") return left_stance ? engine::Link::kLeftShank : engine::Link::kRightShank;
    if (body_ == "swing_shank") return left_stance ? engine::Link::kRightShank : engine::Link::kLeftShank;
    return engine::Link::kTorso;
  }

  model::Vec2 force_ = model::Vec2::Zero(), current_ = model::Vec2::Zero(), impulse_ = model::Vec2::Zero();
  double duration_ = 0.0, start_ = -1.0, started_at_ = -1.0;
  int after_ = 0;
  long steps_ = 0;
  bool started_ = false;
  std::string body_;
  engine::Link link_ = engine::Link::kTorso;
};

/// Either a start time or a touchdown count; after a touchdown either a delay or a phase.
void pushRules(DisturbanceSpec& d) {
  auto given = [&](const char* k) { return d.given.count(k) > 0; };
  requireRule(!(given("start") && given("after_touchdown")),
              fmt::format("{}: give either 'start' or 'after_touchdown', not both", d.whereOf("after_touchdown")));
  if (given("after_touchdown")) {
    requireRule(!(given("delay") && given("phase")),
                fmt::format("{}: give either 'delay' or 'phase' after the touchdown, not both", d.whereOf("phase")));
    if (!given("phase") && !given("delay")) d.values["delay"] = 0.0;
  } else {
    for (const char* k : {"delay", "phase"})
      requireRule(!given(k), fmt::format("{} needs 'after_touchdown'", d.whereOf(k)));
    if (!given("start")) d.values["start"] = 1.0;
  }
}

DisturbanceKind pushKind() {
  return DisturbanceKind{
      .kind = "push",
      .family = "push",
      .summary = "a force on one body for a while, from a time or a touchdown",
      .meaning = "a force on one body at its centre of mass for `duration`, through "
                 "xfrc_applied (added to the Hunt-Crossley ground's own force on a shank). It "
                 "starts at `start`, or `after_touchdown` = k touchdowns observed by the harness "
                 "(a foot other than the last stance foot loaded > 20 N for 3 engine steps after "
                 "10 ms unloaded) plus `delay` s or `phase` × the duration of the step that "
                 "touchdown ended (its start: the previous touchdown, or t = 0)",
      .keys = {numberKey("magnitude", 0.0, 10000.0, "N", "force magnitude", 50.0),
               numberKey("direction_deg", -360.0, 360.0, "deg", "sagittal direction: 0 forward, 90 up", 0.0),
               numberKey("duration", 0.0, 10.0, "s", "how long the force acts", 0.1, true),
               stringKey("body",
                         {"torso", "left_thigh", "left_shank", "right_thigh", "right_shank", "stance_shank",
                          "swing_shank"},
                         "torso",
                         "the pushed body; stance_/swing_shank by the harness's own touchdowns at the push's "
                         "start"),
               numberKey("start", 0.0, 600.0, "s", "start time since the run began", std::nullopt, false,
                         "1 unless `after_touchdown`"),
               integerKey("after_touchdown", 1, 10000, "start after the k-th touchdown the harness observes",
                          std::nullopt, "none"),
               numberKey("delay", 0.0, 10.0, "s", "with `after_touchdown`: seconds after it", std::nullopt, false,
                         "0 with `after_touchdown`"),
               numberKey("phase", 0.0, 1.0, "(fraction)",
                         "with `after_touchdown`, instead of `delay`: the fraction of the step it ended",
                         std::nullopt, false, "none")},
      .rules = pushRules,
      .applied = {{"started_at_s", "s", "time of the first engine step the force acted on (-1: never)"},
                  {"engine_steps_applied", "", "engine steps the force acted on"},
                  {"impulse_x_Ns", "N·s", "the force's impulse, sum of F dt over those steps, world x"},
                  {"impulse_z_Ns", "N·s", "the same, world z"},
                  {"body_link", "",
                   "the link pushed: 0 torso, 1 left thigh, 2 left shank, 3 right thigh, 4 right shank "
                   "(-1: never started)"}}};
}

}  // namespace

FIVELINK_REGISTER_DISTURBANCE(Push, pushKind());

}  // namespace fivelink::harness
