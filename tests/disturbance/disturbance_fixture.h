#pragma once
/// Scenarios with [[disturbance]] entries for the disturbance tests: the
/// committed nominal law (40) walk (4 kHz engine) with entries prepended.
#include <limits>
#include <string>

#include "engine/plant.h"
#include "harness/config/scenario.h"
#include "harness/harness_fixture.h"
#include "harness/run/session.h"

namespace fivelink::harness::test {

/// dehghani_nominal.toml with `entries` (TOML [[disturbance]] text) and
/// top-level `overrides` (dotted keys) applied.
inline Scenario nominalWith(const std::string& entries, const std::string& overrides = "",
                            const std::string& base = "scenarios/dehghani_nominal.toml") {
  std::ifstream in(sourcePath(base));
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  // The entries go before the first table header, after the top-level keys.
  const size_t at = body.find("\n[");
  body.insert(at + 1, entries + "\n");
  static int counter = 0;
  const std::string path = writeScenarioFile("disturbed_" + std::to_string(++counter) + ".toml", body);
  return loadWithOverrides(path, overrides);
}

/// The value `key` that disturbance `entry` reports in the run summary
/// ("applied" of summary.json), NaN if it reports no such key.
inline double appliedValue(const RunSummary& summary, size_t entry, const std::string& key) {
  for (const auto& [k, v] : summary.disturbances.at(entry).applied)
    if (k == key) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

/// The linear-momentum balance of a run over a window: the robot's momentum
/// changes by Σ dt (F_ground + M g) plus whatever else pushes it.
struct Balance {
  model::Vec2 unexplained = model::Vec2::Zero();  ///< M Δv − Σ dt (F_ground + M g), N s
  model::Vec2 pushed = model::Vec2::Zero();       ///< Σ dt F_push read back from the plant, N s
};

/// Steps `session` from t0 to t1 and balances the momentum over that window.
inline Balance balance(Session& session, double t0, double t1) {
  while (session.plant().time() < t0 - 1e-12) EXPECT_TRUE(session.step());
  engine::Plant before(session.plant());
  const model::Vec2 p0 = before.linearMomentum();
  const double m = session.plant().totalMass(), dt = session.plant().timestep();
  Balance b;
  model::Vec2 external = model::Vec2::Zero();
  while (session.plant().time() < t1 - 1e-12) {
    // The push force set for this step is read after it (it is held over the step).
    EXPECT_TRUE(session.step());
    for (int l = 0; l < 5; ++l) b.pushed += session.plant().externalForce(static_cast<engine::Link>(l)) * dt;
    external += dt * (session.contacts()[0].force_W + session.contacts()[1].force_W +
                      model::Vec2(0.0, -9.81 * m));
  }
  engine::Plant after(session.plant());
  b.unexplained = after.linearMomentum() - p0 - external;
  return b;
}

}  // namespace fivelink::harness::test
