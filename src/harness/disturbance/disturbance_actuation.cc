// Actuation kinds: torque_limit (saturation), motor_lag (first-order motors)
// and control_rate (zero-order hold of a slower controller): their keys,
// rules, run-time classes and registrations.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "harness/config/scenario.h"
#include "harness/disturbance/disturbance_registry.h"

namespace fivelink::harness {
namespace {

/// Joint role of chain index i (stance ankle, stance knee, stance hip, swing hip, swing knee).
enum Role { kAnkle = 0, kKnee = 1, kHip = 2 };
constexpr std::array<Role, 5> kRole{kAnkle, kKnee, kHip, kHip, kKnee};
/// Leg of chain index i: 0 = the stance leg, 1 = the swing leg.
constexpr std::array<int, 5> kOnSwing{0, 0, 0, 1, 1};

class TorqueLimit final : public Disturbance {
 public:
  explicit TorqueLimit(const DisturbanceSpec& s) : Disturbance(s) {
    constexpr double kNone = 1e300;
    const double all = s.has("limit") ? s.number("limit") : kNone;
    limit_[kAnkle] = s.has("ankle") ? s.number("ankle") : all;
    limit_[kKnee] = s.has("knee") ? s.number("knee") : all;
    limit_[kHip] = s.has("hip") ? s.number("hip") : all;
  }
  void actuate(model::Vec5& tau, model::Leg, double) override {
    for (int i = 0; i < 5; ++i) {
      const double l = limit_[kRole[i]];
      if (std::abs(tau(i)) > l) ++clipped_;
      tau(i) = std::clamp(tau(i), -l, l);
    }
  }
  DisturbanceRecord record() const override {
    DisturbanceRecord r = Disturbance::record();
    r.applied = {{"joint_steps_clipped", static_cast<double>(clipped_)}};
    return r;
  }

 private:
  std::array<double, 3> limit_{};
  long clipped_ = 0;
};

DisturbanceKind torqueLimitKind() {
  return DisturbanceKind{
      .kind = "torque_limit",
      .family = "actuation",
      .summary = "every joint torque clipped, per joint role",
      .meaning = "every joint torque clipped to ±limit (in file order with motor_lag); hip, knee, ankle "
                 "override it per joint role; at least one of the four is needed",
      .keys = {numberKey("limit", 0.0, 10000.0, "N m", "every joint", std::nullopt, true, "none"),
               numberKey("hip", 0.0, 10000.0, "N m", "hip joints", std::nullopt, true, "`limit`"),
               numberKey("knee", 0.0, 10000.0, "N m", "knee joints", std::nullopt, true, "`limit`"),
               numberKey("ankle", 0.0, 10000.0, "N m", "stance ankle (robots with ankles)", std::nullopt, true,
                         "`limit`")},
      .rules = [](DisturbanceSpec& d) {
        auto given = [&](const char* k) { return d.given.count(k) > 0; };
        requireRule(given("limit") || given("hip") || given("knee") || given("ankle"),
                    fmt::format("{}: needs 'limit' or one of 'hip', 'knee', 'ankle'", d.where));
      },
      .applied = {{"joint_steps_clipped", "",
                   "joint torques clipped, counted per engine step and joint (|torque| above its limit)"}}};
}

class MotorLag final : public Disturbance {
 public:
  explicit MotorLag(const DisturbanceSpec& s) : Disturbance(s), tc_(s.number("time_constant")) {}
  /// τ ← τ_cmd + (τ − τ_cmd) exp(−dt/T): the exact step of τ̇ = (τ_cmd − τ)/T
  /// for a command held over dt; the state is kept per physical joint.
  void actuate(model::Vec5& tau, model::Leg stance, double dt) override {
    if (dt != dt_) {
      dt_ = dt;
      decay_ = std::exp(-dt / tc_);
    }
    const int s = static_cast<int>(stance);
    for (int i = 0; i < 5; ++i) {
      double& y = state_[kOnSwing[i] ? 1 - s : s][kRole[i]];
      y = tau(i) + (y - tau(i)) * decay_;
      tau(i) = y;
    }
  }

 private:
  double tc_, dt_ = -1.0, decay_ = 0.0;
  std::array<std::array<double, 3>, 2> state_{};  ///< [leg][role], N·m
};

DisturbanceKind motorLagKind() {
  return DisturbanceKind{
      .kind = "motor_lag",
      .family = "actuation",
      .summary = "first-order motors between the commanded and the applied torque",
      .meaning = "first-order motors, τ̇ = (τ_cmd − τ)/T, exact per engine step: "
                 "τ ← τ_cmd + (τ − τ_cmd)·exp(−dt/T), per physical joint",
      .keys = {numberKey("time_constant", 0.0, 1.0, "s", "T", 0.005, true)}};
}

class ControlRate final : public Disturbance {
 public:
  explicit ControlRate(const DisturbanceSpec& s) : Disturbance(s), rate_(s.number("rate_hz")) {}
  void prepare(const engine::Plant& plant, const model::FiveLinkModel&) override {
    const double engine_rate = 1.0 / plant.timestep();
    const double n = engine_rate / rate_;
    steps_ = static_cast<int>(std::lround(n));
    if (steps_ < 1 || std::abs(n - steps_) > 1e-6 * n)
      throw ScenarioError(fmt::format("{} = {} must divide the engine rate {} Hz (1/plant.timestep) into a whole "
                                      "number of engine steps (allowed: {} / k Hz, k = 1, 2, ...)",
                                      spec().whereOf("rate_hz"), rate_, engine_rate, engine_rate));
  }
  int engineStepsPerControl() const override { return steps_; }

 private:
  double rate_;
  int steps_ = 1;
};

DisturbanceKind controlRateKind() {
  return DisturbanceKind{
      .kind = "control_rate",
      .family = "actuation",
      .summary = "the controller runs at its own rate, its torque held between updates",
      .meaning = "the controller runs at rate_hz and its torque is held (zero-order hold) "
                 "between updates; rate_hz must divide the engine rate 1/plant.timestep; "
                 "compute() gets the control period as dt. At most one entry",
      .keys = {numberKey("rate_hz", 0.0, 100000.0, "Hz", "controller rate", 1000.0, true)},
      .max_entries = 1};
}

}  // namespace

FIVELINK_REGISTER_DISTURBANCE(TorqueLimit, torqueLimitKind());
FIVELINK_REGISTER_DISTURBANCE(MotorLag, motorLagKind());
FIVELINK_REGISTER_DISTURBANCE(ControlRate, controlRateKind());

}  // namespace fivelink::harness
