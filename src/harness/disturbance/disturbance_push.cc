// kind = "push": a force on one body at its centre of mass, for a duration,
// through engine::Plant::setExternalForce (xfrc_applied).
#include <cmath>

#include "harness/disturbance/disturbance.h"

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

}  // namespace

std::unique_ptr<Disturbance> makePush(const DisturbanceSpec& spec) { return std::make_unique<Push>(spec); }

}  // namespace fivelink::harness
