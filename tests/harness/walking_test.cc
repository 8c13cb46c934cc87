// Issue 6 CI requirement: seed 002 law (40) walks 6 steps of the optimised
// 0.35 m gait on the rigid MuJoCo plant, and the per-step ζ0 of the engine
// stays close to the analytic hybrid simulation from the same start.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

TEST(Walking, NominalSixStepsMatchTheAnalyticReplay) {
  const Scenario s = loadWithOverrides(sourcePath("scenarios/dehghani_nominal.toml"),
                                       "stop.max_steps = 6\ncontroller.options.analytic_steps = 6\n");
  const RunResult r = runQuiet(s);
  const nlohmann::json& m = r.metrics;
  std::printf("walk: fell=%d steps=%d t=%.3f s, engine-vs-analytic max rel %.4f, max friction ratio %.3f\n",
              r.fell, r.steps, r.duration_s, m.value("zeta0_engine_vs_analytic_max_rel", -1.0),
              m.value("max_friction_ratio", -1.0));
  ASSERT_FALSE(r.fell) << r.fall_reason << r.error;
  EXPECT_EQ(r.steps, 6);

  // Engine vs analytic ζ0. The analytic replay has a pinned stance foot and
  // instantaneous rigid impacts; the engine's contact is a stiff spring-damper
  // whose impact lasts a few ms and the stance foot creeps (~3 mm per step).
  // Observed 1.15 % over these 6 steps (~1.7 % over 20: it accumulates);
  // 4 % leaves room for that drift while still catching a wrong ζ
  // measurement (e.g. the missing stance-foot velocity term, a >10 % error).
  ASSERT_TRUE(m.contains("zeta0_engine_vs_analytic_max_rel"));
  EXPECT_EQ(m["zeta0_engine_vs_analytic_steps_compared"].get<int>(), 6);
  EXPECT_LT(m["zeta0_engine_vs_analytic_max_rel"].get<double>(), 0.04);
  EXPECT_FALSE(m.contains("analytic_failure")) << m["analytic_failure"];

  // ζ0 per step (the start plus one per touchdown) stays at the fixed point:
  // observed a slow drift to -1.15 % after 6 steps (contact softness shifts
  // the engine's fixed point; MUJOCO-NOTES.md); 5 % is the bound on
  // zeta0_offset.
  const std::vector<double> z = m["zeta0"].get<std::vector<double>>();
  const double zp = m["zeta0_predicted"].get<double>();
  ASSERT_EQ(z.size(), 7u);
  for (size_t k = 0; k < z.size(); ++k) {
    std::printf("  zeta0[%zu] = %.5f (predicted %.5f, rel %.4f)\n", k, z[k], zp, (z[k] - zp) / zp);
    EXPECT_NEAR(z[k], zp, 0.05 * std::abs(zp)) << "step " << k;
  }

  // Step lengths: the gait's 0.35 m (observed 0.3531-0.3536 m: foot slip and
  // the touchdown-detection delay add a few mm); 0.30-0.40 m.
  const auto& per_step = m["per_step"];
  ASSERT_EQ(per_step.size(), 6u);
  for (size_t k = 0; k < per_step.size(); ++k) {
    const double len = per_step[k]["length"].get<double>();
    std::printf("  step %zu: length %.4f m, duration %.4f s, max |Ft|/Fn %.3f, slip %.3f mm\n", k, len,
                per_step[k]["duration"].get<double>(), per_step[k]["max_friction_ratio"].get<double>(),
                per_step[k]["stance_slip_mm"].get<double>());
    EXPECT_GT(len, 0.30) << "step " << k;
    EXPECT_LT(len, 0.40) << "step " << k;
  }

  // Issue 6: summary.json carries the walking keys at the top level.
  const nlohmann::json summary = r.summary();
  for (const char* key : {"fell", "steps", "zeta0", "zeta0_predicted", "zeta0_converged", "zeta0_offset",
                          "steps_to_converge", "max_friction_ratio", "min_normal_force"})
    EXPECT_TRUE(summary.contains(key)) << "summary.json lacks top-level '" << key << "'";

  // Friction needed while the stance foot is loaded: observed 0.26 on every
  // step. The plants' μ is 1 (no sustained sliding below it); seed 002 claims
  // μ = 0.5 suffices for this gait, which the engine confirms with 2x margin.
  EXPECT_LT(m["max_friction_ratio"].get<double>(), 0.5);
}

}  // namespace
}  // namespace fivelink::harness::test

namespace fivelink::harness::test {
namespace {

// Issue 6 "Done when": both compliant-ground runs walk at least 15 steps, with
// about 3 mm of penetration under a loaded foot. Runs the suite scenarios as
// shipped (about 0.3 s each), only without the analytic replay.
class CompliantWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(CompliantWalk, WalksFifteenStepsAtAboutThreeMillimetres) {
  const Scenario s = loadWithOverrides(sourcePath(std::string("scenarios/") + GetParam() + ".toml"),
                                       "stop.max_steps = 15\ncontroller.options.analytic_steps = 0\n");
  const RunResult r = runQuiet(s);
  const nlohmann::json& m = r.metrics;
  ASSERT_FALSE(r.fell) << r.fall_reason << r.error;
  EXPECT_EQ(r.steps, 15);
  // Mean penetration of a loaded foot. Observed: Hunt-Crossley 2.94 mm (static
  // formula 3.01 mm); MuJoCo soft 2.64 mm (static 3.0 mm; its overdamped normal
  // settles with b/k = 0.14 s, so a walking foot stays a little above it). The
  // issue's band is 2-4 mm.
  for (const char* leg : {"left", "right"}) {
    const double pen = m["mean_loaded_penetration_mm"][leg].get<double>();
    std::printf("%s: %s foot mean loaded penetration %.3f mm, slip %.2f mm\n", GetParam(), leg, pen,
                m["foot_slip_mm"][leg].get<double>());
    EXPECT_GT(pen, 2.0) << leg;
    EXPECT_LT(pen, 4.0) << leg;
  }
  // The walk stays near the rigid-impact fixed point ζ0* (10.91): observed
  // -1.0 % (MuJoCo soft, b = 200) and +7.5 % (Hunt-Crossley, 15 steps). A
  // decaying walk (b = 38 in the soft plant: 8.3 after 8 steps, -24 %) or a
  // wrong ζ measurement falls outside ±12 %.
  const double offset = m["zeta0_offset"].get<double>();
  std::printf("%s: zeta0_offset %.4f\n", GetParam(), offset);
  EXPECT_LT(std::abs(offset), 0.12);
}

INSTANTIATE_TEST_SUITE_P(Grounds, CompliantWalk,
                         ::testing::Values("dehghani_soft_native", "dehghani_hunt_crossley"));

}  // namespace
}  // namespace fivelink::harness::test
