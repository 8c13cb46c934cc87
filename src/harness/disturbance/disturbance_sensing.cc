// Sensing kinds: sensor_noise, quantization and sensor_delay act on the
// observation the controller gets (the evaluators keep the true one): their
// keys, run-time classes and registrations.
#include <cmath>
#include <cstdint>
#include <vector>

#include "harness/disturbance/disturbance_registry.h"
#include "model/impact.h"

namespace fivelink::harness {
namespace {

/// splitmix64 stream: uniform doubles in [0, 1) from the top 53 bits.
class Uniform {
 public:
  explicit Uniform(uint64_t seed) : state_(seed) {}
  double next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  /// Standard normal (Box–Muller: √(−2 ln u1) cos(2π u2), u1 ∈ (0, 1]).
  double normal() {
    const double u1 = 1.0 - next(), u2 = next();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  uint64_t state_;
};

class SensorNoise final : public Disturbance {
 public:
  explicit SensorNoise(const DisturbanceSpec& s)
      : Disturbance(s), angle_(s.number("angle_std")), rate_(s.number("velocity_std")),
        rng_(static_cast<uint64_t>(s.integer("seed"))) {}
  void sense(controllers::Observation& obs) override {
    for (int i = 0; i < 5; ++i) obs.state.theta(i) += angle_ * rng_.normal();
    for (int i = 0; i < 5; ++i) obs.state.dtheta(i) += rate_ * rng_.normal();
  }

 private:
  double angle_, rate_;
  Uniform rng_;
};

DisturbanceKind sensorNoiseKind() {
  return DisturbanceKind{
      .kind = "sensor_noise",
      .family = "sensing",
      .summary = "Gaussian noise on every measured link angle and rate, seeded",
      .meaning = "Gaussian noise on every measured link angle θ and rate θ̇ the controller "
                 "sees (seeded splitmix64 + Box–Muller, a new draw per control update)",
      .keys = {numberKey("angle_std", 0.0, 0.5, "rad", "σ of the angle noise", 0.001),
               numberKey("velocity_std", 0.0, 50.0, "rad/s", "σ of the rate noise", 0.01),
               integerKey("seed", 0, 2147483647, "noise seed", 1)}};
}

class Quantization final : public Disturbance {
 public:
  explicit Quantization(const DisturbanceSpec& s)
      : Disturbance(s), step_(2.0 * M_PI / static_cast<double>(s.integer("counts_per_rev"))) {}
  void sense(controllers::Observation& obs) override {
    for (int i = 0; i < 5; ++i) obs.state.theta(i) = std::round(obs.state.theta(i) / step_) * step_;
  }

 private:
  double step_;
};

DisturbanceKind quantizationKind() {
  return DisturbanceKind{
      .kind = "quantization",
      .family = "sensing",
      .summary = "measured link angles rounded to an encoder's resolution",
      .meaning = "every measured link angle θ rounded to the nearest multiple of "
                 "2π/counts_per_rev (an encoder); rates are left as measured",
      .keys = {integerKey("counts_per_rev", 4, 1 << 24, "encoder counts per revolution", 4096)}};
}

class SensorDelay final : public Disturbance {
 public:
  explicit SensorDelay(const DisturbanceSpec& s)
      : Disturbance(s), periods_(static_cast<int>(s.integer("periods"))), ring_(static_cast<size_t>(periods_) + 1) {}
  /// A delayed state across a touchdown is relabelled with the plant's own model.
  void prepare(const engine::Plant&, const model::FiveLinkModel& truth) override { truth_ = &truth; }
  /// Returns the observation of `periods` updates ago (the first one until
  /// that many have been seen); the time stays the current one.
  void sense(controllers::Observation& obs) override {
    const size_t n = ring_.size();
    ring_[written_ % n] = obs;
    const long back = written_ >= periods_ ? written_ - periods_ : 0;
    ++written_;
    const double t = obs.t;
    const model::Leg stance = obs.state.stance;
    obs = ring_[static_cast<size_t>(back) % n];
    obs.t = t;
    if (obs.state.stance != stance) obs.state = model::relabel(obs.state, *truth_);
  }

 private:
  const model::FiveLinkModel* truth_ = nullptr;
  int periods_;
  std::vector<controllers::Observation> ring_;
  long written_ = 0;
};

DisturbanceKind sensorDelayKind() {
  return DisturbanceKind{
      .kind = "sensor_delay",
      .family = "sensing",
      .summary = "the controller sees the measurement of a few control updates ago",
      .meaning = "the controller sees the measurement of `periods` control updates ago "
                 "(θ, θ̇, hip, foot forces; a delayed state across a touchdown is relabelled "
                 "onto the current stance leg); the first update repeats the initial state",
      .keys = {integerKey("periods", 0, 1000,
                          "delay in control periods (one period = one engine step without control_rate)", 1)}};
}

}  // namespace

FIVELINK_REGISTER_DISTURBANCE(SensorNoise, sensorNoiseKind());
FIVELINK_REGISTER_DISTURBANCE(Quantization, quantizationKind());
FIVELINK_REGISTER_DISTURBANCE(SensorDelay, sensorDelayKind());

}  // namespace fivelink::harness
