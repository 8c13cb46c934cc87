// Sensing disturbances change what the controller sees, not the plant's
// measurement: a delayed trace is the true one shifted by the delay, noise
// has the stated standard deviation (seeded, reproducible), quantized angles
// lie on the count grid.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "disturbance_fixture.h"

namespace fivelink::harness::test {
namespace {

struct Traces {
  std::vector<model::Vec5> truth, seen, truth_rate, seen_rate;
};

/// The true measurement before each step and what the controller saw in it.
Traces record(const Scenario& s, int steps) {
  Session session(s, false, false);
  Traces t;
  for (int i = 0; i < steps; ++i) {
    t.truth.push_back(session.observation().state.theta);
    t.truth_rate.push_back(session.observation().state.dtheta);
    EXPECT_TRUE(session.step());
    t.seen.push_back(session.sensed().state.theta);
    t.seen_rate.push_back(session.sensed().state.dtheta);
  }
  return t;
}

TEST(SensingTest, DelayedTraceIsTheTrueOneShifted) {
  // 1000 steps = 0.25 s, before the first touchdown (no relabelling inside).
  const Traces t = record(nominalWith("[[disturbance]]\nkind = \"sensor_delay\"\nperiods = 5\n"), 1000);
  for (size_t k = 0; k < t.seen.size(); ++k) {
    const model::Vec5& expected = t.truth[k >= 5 ? k - 5 : 0];
    ASSERT_EQ(t.seen[k], expected) << "step " << k;  // bit for bit: a copy, not an estimate
  }
  // The shift is real: the delayed trace differs from the undelayed one.
  EXPECT_GT((t.seen[500] - t.truth[500]).norm(), 1e-6);
}

TEST(SensingTest, DelayCountsControlPeriods) {
  // 1 kHz control on the 4 kHz engine, 2 periods = 8 engine steps.
  const Traces t = record(nominalWith("[[disturbance]]\nkind = \"control_rate\"\nrate_hz = 1000.0\n"
                                      "[[disturbance]]\nkind = \"sensor_delay\"\nperiods = 2\n"),
                          400);
  for (size_t k = 8; k < t.seen.size(); k += 4) ASSERT_EQ(t.seen[k], t.truth[k - 8]) << "step " << k;
}

TEST(SensingTest, NoiseHasTheStatedStdAndIsReproducible) {
  const std::string entry = "[[disturbance]]\nkind = \"sensor_noise\"\nangle_std = 0.002\nvelocity_std = 0.05\nseed = ";
  const Traces a = record(nominalWith(entry + "7\n"), 2000);
  double sum = 0, sq = 0, sum_v = 0, sq_v = 0;
  int n = 0;
  for (size_t k = 0; k < a.seen.size(); ++k)
    for (int i = 0; i < 5; ++i) {
      const double e = a.seen[k](i) - a.truth[k](i), ev = a.seen_rate[k](i) - a.truth_rate[k](i);
      sum += e;
      sq += e * e;
      sum_v += ev;
      sq_v += ev * ev;
      ++n;
    }
  const double std_a = std::sqrt(sq / n - (sum / n) * (sum / n));
  const double std_v = std::sqrt(sq_v / n - (sum_v / n) * (sum_v / n));
  // n = 10 000 draws: the sample std is within 1/√(2n) = 0.7 % of σ (1σ);
  // 4 % is more than 5σ. The mean is within 4σ/√n = 0.04 σ.
  EXPECT_NEAR(std_a, 0.002, 0.04 * 0.002);
  EXPECT_NEAR(std_v, 0.05, 0.04 * 0.05);
  EXPECT_NEAR(sum / n, 0.0, 0.04 * 0.002);
  const Traces again = record(nominalWith(entry + "7\n"), 50);
  const Traces other = record(nominalWith(entry + "8\n"), 50);
  for (size_t k = 0; k < 50; ++k) ASSERT_EQ(again.seen[k], a.seen[k]) << "same seed, step " << k;
  EXPECT_NE(other.seen[10], a.seen[10]);
}

TEST(SensingTest, QuantizedAnglesLieOnTheCountGrid) {
  const Traces t = record(nominalWith("[[disturbance]]\nkind = \"quantization\"\ncounts_per_rev = 1024\n"), 400);
  const double q = 2.0 * M_PI / 1024.0;
  bool moved = false;
  for (size_t k = 0; k < t.seen.size(); ++k)
    for (int i = 0; i < 5; ++i) {
      const double counts = t.seen[k](i) / q;
      ASSERT_NEAR(counts, std::round(counts), 1e-9) << "step " << k << " link " << i + 1;
      ASSERT_LE(std::abs(t.seen[k](i) - t.truth[k](i)), 0.5 * q + 1e-12);
      moved = moved || t.seen[k](i) != t.truth[k](i);
    }
  EXPECT_TRUE(moved);
}

}  // namespace
}  // namespace fivelink::harness::test
