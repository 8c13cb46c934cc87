// The user's own disturbance kind of user_disturbance_kind.cc (steady_force,
// a constant horizontal force on the torso), linked into the extra-type test
// build only: it is registered as a user kind and kept out of the generated
// pages, a scenario that uses it runs on the engine, summary.json reports its
// keys and what it applied, and the robot's momentum shows its force.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "disturbance/disturbance_fixture.h"
#include "harness/config/scenario_keys.h"
#include "harness/disturbance/disturbance_registry.h"
#include "studies/catalog.h"

namespace fivelink::harness::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kKind = "steady_force";

/// The nominal law (40) walk (4 kHz engine) with a 60 N forward force on the
/// torso from 0.1 s, for 0.3 s.
Scenario windy() {
  return nominalWith("[[disturbance]]\nkind = \"steady_force\"\nname = \"wind\"\nforce_x = 60.0\nstart = 0.1\n",
                     "stop.duration = 0.3\n");
}

TEST(UserDisturbanceKind, IsRegisteredAsAUserKindFromItsOwnFile) {
  const DisturbanceKind* k = findDisturbanceKind(kKind);
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->builtin);
  EXPECT_EQ(k->source_file, "user_disturbance_kind.cc");
  EXPECT_THAT(builtinDisturbanceKinds(), Not(::testing::Contains(kKind)));
  EXPECT_THAT(disturbanceKindNames(), ::testing::Contains(kKind));
  // The registration found the one loop hook its class overrides.
  const Scenario s = windy();
  const auto d = makeDisturbance(s.disturbances.at(0));
  EXPECT_TRUE(d->hooks().forces);
  EXPECT_FALSE(d->hooks().sense);
  EXPECT_FALSE(d->hooks().actuate);
}

TEST(UserDisturbanceKind, IsListedAsUserButLeftOutOfEveryGeneratedPage) {
  bool listed = false;
  for (const auto& e : catalogEntries(CatalogKind::kDisturbances)) {
    if (e.name != kKind) continue;
    listed = true;
    EXPECT_FALSE(e.builtin);
    EXPECT_EQ(e.source, "user (user_disturbance_kind.cc)");
    EXPECT_EQ(e.summary, "push: a constant horizontal force on the torso from a time on");
  }
  EXPECT_TRUE(listed);
  EXPECT_THAT(scenarioKeysMarkdown(), Not(HasSubstr(kKind)));
  EXPECT_THAT(catalogMarkdown(CatalogKind::kDisturbances), Not(HasSubstr(kKind)));
}

TEST(UserDisturbanceKind, ItsKeysAreCheckedAndUnknownKindsListIt) {
  std::string e = scenarioErrorOf([] { nominalWith("[[disturbance]]\nkind = \"steady_force\"\nforce_x = 0.0\n"); });
  EXPECT_THAT(e, HasSubstr("disturbance[0].force_x' = 0 is no force")) << e;
  e = scenarioErrorOf([] { nominalWith("[[disturbance]]\nkind = \"steady_force\"\nforce_x = 900.0\n"); });
  EXPECT_THAT(e, HasSubstr("[-500, 500] N")) << e;
  e = scenarioErrorOf([] { nominalWith("[[disturbance]]\nkind = \"wind\"\n"); });
  EXPECT_THAT(e, HasSubstr("disturbance[0].kind")) << e;
  EXPECT_THAT(e, HasSubstr(kKind)) << e;  // the registered kinds, the user's among them
  EXPECT_THAT(e, HasSubstr("push")) << e;
}

TEST(UserDisturbanceKind, RunsOnTheEngineAndSummaryJsonReportsItsKeysAndImpulse) {
  const Scenario s = windy();
  const fs::path out = scratchDir("steady_force_run");
  RunOptions o;
  o.out_dir = out.string();
  o.quiet = true;
  o.plots = false;
  double dt = 0.0;
  o.on_finished = [&dt](const Session& session) { dt = session.plant().timestep(); };
  const RunResult r = runScenario(s, o);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.error << r.fall_detail;
  std::ifstream in(out / "summary.json");
  ASSERT_TRUE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("disturbances"));
  ASSERT_EQ(j["disturbances"].size(), 1u);
  const nlohmann::json& d = j["disturbances"][0];
  EXPECT_EQ(d["kind"], kKind);
  EXPECT_EQ(d["name"], "wind");
  EXPECT_EQ(d["keys"]["force_x"].get<double>(), 60.0);
  EXPECT_EQ(d["keys"]["start"].get<double>(), 0.1);
  // On from the step whose midpoint passes 0.1 s: every engine step but the
  // first 0.1 s / dt (400 of 0.25 ms) carries F, so F·dt per step.
  ASSERT_EQ(dt, 0.00025);
  const long before = std::lround(0.1 / dt);
  EXPECT_EQ(d["applied"]["engine_steps_applied"].get<double>(), static_cast<double>(r.engine_steps - before));
  EXPECT_NEAR(d["applied"]["impulse_x_Ns"].get<double>(), 60.0 * dt * (r.engine_steps - before), 1e-9);
  // schema.json lists the user kind and joins its leaves' meanings to push's
  // (the same names, the same unit).
  std::ifstream schema_in(out / "schema.json");
  const nlohmann::json schema = nlohmann::json::parse(schema_in);
  std::map<std::string, nlohmann::json> entry;
  for (const auto& e : schema["summary"]) entry[e["key"].get<std::string>()] = e;
  EXPECT_THAT(entry.at("disturbances[].kind")["meaning"].get<std::string>(), HasSubstr(", steady_force"));
  const nlohmann::json& impulse = entry.at("disturbances[].applied.impulse_x_Ns");
  EXPECT_EQ(impulse["unit"], "N·s");
  EXPECT_THAT(impulse["meaning"].get<std::string>(), HasSubstr("push: the force's impulse"));
  EXPECT_THAT(impulse["meaning"].get<std::string>(),
              HasSubstr("; steady_force: the force's impulse, sum of F dt, world x"));
  EXPECT_THAT(entry.at("disturbances[].applied.engine_steps_applied")["meaning"].get<std::string>(),
              HasSubstr("steady_force: engine steps the force acted on"));
}

TEST(UserDisturbanceKind, TheRobotsMomentumChangesByItsImpulse) {
  // Over [0.19, 0.25] s the momentum the ground and gravity do not explain is
  // the kind's F·T = 60 N × 0.06 s forward, to 1 % of it (the push test's
  // bound: the mass matrix changes within each semi-implicit Euler step).
  const Scenario s = windy();
  Session session(s, false, false);
  const Balance b = balance(session, 0.19, 0.25);
  const double impulse = 60.0 * 0.06, tol = 0.01 * impulse;
  EXPECT_NEAR(b.pushed.x(), impulse, 1e-9);
  EXPECT_NEAR(b.pushed.y(), 0.0, 1e-12);
  EXPECT_NEAR(b.unexplained.x(), impulse, tol);
  EXPECT_NEAR(b.unexplained.y(), 0.0, tol);
  // The same walk without it: nothing is left unexplained (the test can fail).
  Scenario none = s;
  none.disturbances.clear();
  Session quiet(none, false, false);
  const Balance q = balance(quiet, 0.19, 0.25);
  EXPECT_LT(q.unexplained.norm(), tol);
  EXPECT_EQ(q.pushed.norm(), 0.0);
  std::printf("steady_force: unexplained (%.4f, %.4f) N s with it, |.| = %.4f N s without; F T = %.4f N s\n",
              b.unexplained.x(), b.unexplained.y(), q.unexplained.norm(), impulse);
}

}  // namespace
}  // namespace fivelink::harness::test
