// Actuation kinds: torque_limit (saturation), motor_lag (first-order motors)
// and control_rate (zero-order hold of a slower controller).
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "harness/config/scenario.h"
#include "harness/disturbance/disturbance.h"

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

class ControlRate final : public Disturbance {
 public:
  explicit ControlRate(const DisturbanceSpec& s) : Disturbance(s), rate_(s.number("rate_hz")) {}
  void prepare(const engine::Plant& plant) override {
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

}  // namespace

std::unique_ptr<Disturbance> makeActuation(const DisturbanceSpec& spec) {
  if (spec.kind == "torque_limit") return std::make_unique<TorqueLimit>(spec);
  if (spec.kind == "motor_lag") return std::make_unique<MotorLag>(spec);
  return std::make_unique<ControlRate>(spec);
}

}  // namespace fivelink::harness
