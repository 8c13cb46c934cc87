// Seed 002 law (40) walks 6 steps of the optimised
// 0.35 m gait on the rigid MuJoCo plant, and the per-step ζ0 of the engine
// stays close to the analytic hybrid simulation from the same start.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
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
  std::printf("walk: %s steps=%d t=%.3f s, engine-vs-analytic max rel %.4f, max friction ratio %.3f\n",
              toString(r.status), r.steps, r.duration_s, m.value("zeta0_engine_vs_analytic_max_rel", -1.0),
              m.value("max_friction_ratio", -1.0));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_EQ(r.steps, 6);

  // Engine vs analytic ζ0. The analytic replay has a pinned stance foot and
  // instantaneous rigid impacts; the engine's contact is a stiff spring-damper
  // whose impact lasts a few ms and the stance foot slides ~1 mm per touchdown.
  // Observed 1.15 % over these 6 steps (~1.7 % over 20: it accumulates);
  // 4 % leaves room for that drift while still catching a wrong ζ
  // measurement (e.g. the missing stance-foot velocity term, a >10 % error).
  ASSERT_TRUE(m.contains("zeta0_engine_vs_analytic_max_rel"));
  EXPECT_EQ(m["zeta0_engine_vs_analytic_steps_compared"].get<int>(), 6);
  EXPECT_LT(m["zeta0_engine_vs_analytic_max_rel"].get<double>(), 0.04);
  EXPECT_FALSE(m.contains("analytic_failure")) << m["analytic_failure"];

  // ζ0 per step (the start plus one per touchdown) stays at the fixed point:
  // observed a slow drift to -1.15 % after 6 steps (contact softness shifts
  // the engine's fixed point, docs/results/dehghani.md); the bound on
  // zeta0_offset is 5 %.
  const std::vector<double> z = m["zeta0"].get<std::vector<double>>();
  const double zp = m["zeta0_predicted"].get<double>();
  ASSERT_EQ(z.size(), 7u);
  for (size_t k = 0; k < z.size(); ++k) {
    std::printf("  zeta0[%zu] = %.5f (predicted %.5f, rel %.4f)\n", k, z[k], zp, (z[k] - zp) / zp);
    EXPECT_NEAR(z[k], zp, 0.05 * std::abs(zp)) << "step " << k;
  }

  // Step lengths: the gait's 0.35 m (observed 0.3531-0.3536 m: the sphere's
  // rolling, slip and the touchdown-detection delay add a few mm); 0.30-0.40 m.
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

  // summary.json carries the walking keys at the top level, and
  // every step the per-step keys; ζ0 of a step is the one just after its
  // touchdown (zeta0[k + 1]).
  const nlohmann::json summary = r.summary();
  for (const char* key : {"status", "steps", "zeta0", "zeta0_predicted", "zeta0_converged", "zeta0_offset",
                          "steps_to_converge", "max_friction_ratio", "min_normal_force"})
    EXPECT_TRUE(summary.contains(key)) << "summary.json lacks top-level '" << key << "'";
  for (size_t k = 0; k < per_step.size(); ++k) {
    const nlohmann::json& st = per_step[k];
    for (const char* key : {"zeta0", "x_touchdown", "length", "duration", "peak_swing_height", "max_friction_ratio",
                            "min_normal_force", "stance_slip_mm", "peak_torque", "rms_tracking_error_rad"})
      EXPECT_TRUE(st.contains(key) && !st[key].is_null()) << "per_step[" << k << "] lacks '" << key << "'";
    EXPECT_DOUBLE_EQ(st["zeta0"].get<double>(), z[k + 1]);
    // Touchdown x chains the step lengths: x_k - x_(k-1) = length_k.
    if (k > 0) {
      EXPECT_NEAR(st["x_touchdown"].get<double>() - per_step[k - 1]["x_touchdown"].get<double>(),
                  st["length"].get<double>(), 1e-12);
    }
    // The gait lifts the swing foot ~50 mm (observed 49.98-50.01 mm).
    EXPECT_NEAR(st["peak_swing_height"].get<double>(), 0.05, 0.005) << k;
    // Tracking stays tight on the rigid plant: observed 3-4e-4 rad RMS.
    EXPECT_LT(st["rms_tracking_error_rad"].get<double>(), 0.005) << k;
    // The stance foot carries about half the weight at the end of the step
    // (observed 74-76 N in single support; 147 N is the full weight).
    EXPECT_GT(st["min_normal_force"].get<double>(), 40.0) << k;
    for (const char* j : {"stance_knee", "stance_hip", "swing_hip", "swing_knee"})
      EXPECT_GT(st["peak_torque"][j].get<double>(), 1.0) << k << " " << j;
  }

  // Friction needed while the stance foot is loaded in single support:
  // observed 0.26 on every step (0.20 in the touchdown transfer). Seed 002
  // claims μ = 0.5 suffices for this gait; the engine confirms it with a 2x margin.
  EXPECT_LT(m["max_friction_ratio_single_support"].get<double>(), 0.5);
  for (size_t k = 0; k < per_step.size(); ++k)
    EXPECT_LT(per_step[k]["max_friction_ratio_transfer"].get<double>(), 0.5) << k;

  // Actuator work per step, ∫ Σ|τ_j ω_j| dt on the plant, against the gait
  // design's ∫ Σ|ω'_j u_j| ds of the same gait (models/gaits/dehghani_step035.json,
  // predicted.actuator_work = 3.57 J): observed 3.69 J over 25 steps. The
  // engine's impacts last a few ms and law (40) corrects the drift of the
  // fixed point (-1.7 %), so 10 % is the band; a missing joint, a wrong sign
  // of ω or a wrong dt is off by more than 20 %.
  double work = 0.0;
  for (const auto& st : per_step) work += st["actuator_work"].get<double>();
  const double mean_work = work / static_cast<double>(per_step.size());
  EXPECT_NEAR(m["actuator_work_per_step"].get<double>(), mean_work, 1e-12);
  EXPECT_NEAR(mean_work, 3.57, 0.1 * 3.57);
  // Cost of transport = Σ work / (m g Σ length): the weight it implies is
  // the robot's full weight, 147 N (15 kg), to the rounding of the file.
  double length = 0.0, peak = 0.0;
  for (const auto& st : per_step) {
    length += st["length"].get<double>();
    for (const char* j : {"stance_knee", "stance_hip", "swing_hip", "swing_knee"})
      peak = std::max(peak, st["peak_torque"][j].get<double>());
  }
  EXPECT_NEAR(work / (m["cost_of_transport"].get<double>() * length), 147.15, 0.5);
  EXPECT_EQ(m["peak_torque"].get<double>(), peak);
}

// A late touchdown (a down-step lands after s = 1) continues q_d(s) past 1
// (late_touchdown = "quadratic", the default) and the walk goes on; the
// extrapolated quintic cannot land a -30 mm step (it falls within the step).
TEST(Walking, LateTouchdownContinuesPastTheEndOfTheGait) {
  const Scenario down = loadWithOverrides(sourcePath("scenarios/dehghani_stairdown20.toml"),
                                          "stop.max_steps = 6\nplant.step.height = -0.03\n");
  const RunResult r = runQuiet(down);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_EQ(r.steps, 6);
  // The step landing on the lower ground is touchdown 2 (observed s = 1.13).
  const std::vector<double> s_td = r.metrics["s_at_touchdown"].get<std::vector<double>>();
  ASSERT_GE(s_td.size(), 2u);
  EXPECT_GT(s_td[1], 1.05);
  EXPECT_EQ(r.metrics["stair_touchdown"].get<int>(), 2);

  const Scenario quintic = loadWithOverrides(
      sourcePath("scenarios/dehghani_stairdown20.toml"),
      "stop.max_steps = 6\nplant.step.height = -0.03\ncontroller.options.late_touchdown = \"quintic\"\n");
  const RunResult q = runQuiet(quintic);
  EXPECT_EQ(q.status, RunStatus::kFell) << "the quintic continuation was expected to fall off a -30 mm step";
  EXPECT_LT(q.steps, 2);
}

}  // namespace
}  // namespace fivelink::harness::test

namespace fivelink::harness::test {
namespace {

// Both compliant-ground runs (seed 002 §7) walk at least 15 steps, with
// about 3 mm of penetration under a loaded foot. Runs the suite scenarios as
// shipped (about 0.3 s each), only without the analytic replay.
class CompliantWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(CompliantWalk, WalksFifteenStepsAtAboutThreeMillimetres) {
  const Scenario s = loadWithOverrides(sourcePath(std::string("scenarios/") + GetParam() + ".toml"),
                                       "stop.max_steps = 15\ncontroller.options.analytic_steps = 0\n");
  const RunResult r = runQuiet(s);
  const nlohmann::json& m = r.metrics;
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_EQ(r.steps, 15);
  // Mean penetration of a loaded foot. Observed: Hunt-Crossley 2.94 mm (static
  // formula 3.01 mm); MuJoCo soft 2.64 mm (static 3.0 mm; its overdamped normal
  // settles with b/k = 0.14 s, so a walking foot stays a little above it). The
  // accepted band is 2-4 mm (seed 002 §7: about 3 mm).
  for (const char* leg : {"left", "right"}) {
    const double pen = m["mean_loaded_penetration_mm"][leg].get<double>();
    std::printf("%s: %s foot mean loaded penetration %.3f mm, slip %.2f mm\n", GetParam(), leg, pen,
                m["foot_slip_mm"][leg].get<double>());
    EXPECT_GT(pen, 2.0) << leg;
    EXPECT_LT(pen, 4.0) << leg;
  }
  // The walk stays near the rigid-impact fixed point ζ0* (10.91): observed
  // -1.0 % (MuJoCo soft, b = 200) and +7.6 % (Hunt-Crossley, 15 steps). A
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

namespace fivelink::harness::test {
namespace {

// The 20 mm stair run (seed 002's unexpected up-step) walks 15 steps and
// re-converges; the perturbed start (0.8 ζ0*) converges.
TEST(Walking, StairAndPerturbedStartReconverge) {
  const RunResult stair = runQuiet(loadWithOverrides(sourcePath("scenarios/dehghani_stair20.toml"),
                                                     "stop.max_steps = 15\ncontroller.options.analytic_steps = 0\n"));
  ASSERT_EQ(stair.status, RunStatus::kCompleted) << stair.fall_detail << stair.error;
  EXPECT_EQ(stair.steps, 15);
  const nlohmann::json& ms = stair.metrics;
  // The step lands at touchdown 2 (x_start between the 1st and 2nd footholds);
  // back within 2 % after 4 touchdowns (observed 4 at 15 and at 20 steps);
  // 8 leaves room, a walk that does not settle gives null.
  EXPECT_EQ(ms["stair_touchdown"].get<int>(), 2);
  ASSERT_TRUE(ms["steps_to_reconverge"].is_number_integer()) << ms["steps_to_reconverge"];
  EXPECT_LE(ms["steps_to_reconverge"].get<int>(), 8);
  EXPECT_TRUE(ms["zeta0_settled"].get<bool>());

  const RunResult pert = runQuiet(loadWithOverrides(sourcePath("scenarios/dehghani_perturbed.toml"),
                                                    "controller.options.analytic_steps = 0\n"));
  ASSERT_EQ(pert.status, RunStatus::kCompleted) << pert.fall_detail << pert.error;
  const nlohmann::json& mp = pert.metrics;
  // Observed 10 of 20 steps (the Poincaré map predicts 10-11); 14 leaves room.
  ASSERT_TRUE(mp["steps_to_converge"].is_number_integer()) << mp["steps_to_converge"];
  EXPECT_LE(mp["steps_to_converge"].get<int>(), 14);
  EXPECT_GE(mp["steps_to_converge"].get<int>(), 5);  // it really starts off the fixed point
  EXPECT_LT(std::abs(mp["zeta0_offset"].get<double>()), 0.05);
}

}  // namespace
}  // namespace fivelink::harness::test

namespace fivelink::harness::test {
namespace {

// RABBIT (Chevallereau et al. 2003) walks seed 002's design on MuJoCo: the
// three suite scenarios as shipped, 15 steps each without the analytic replay.
class RabbitWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(RabbitWalk, WalksFifteenStepsNearTheFixedPoint) {
  const Scenario s = loadWithOverrides(sourcePath(std::string("scenarios/") + GetParam() + ".toml"),
                                       "stop.max_steps = 15\ncontroller.options.analytic_steps = 0\n");
  const RunResult r = runQuiet(s);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  EXPECT_EQ(r.steps, 15);
  // Observed after 15 steps: rigid -1.3 %, stair -1.3 %, soft +2.7 % from the
  // rigid-impact zeta0* = 16.78; a decaying walk or a wrong zeta measurement
  // would leave the +-8 % band.
  const double offset = r.metrics["zeta0_offset"].get<double>();
  std::printf("%s: zeta0_offset %.4f\n", GetParam(), offset);
  EXPECT_LT(std::abs(offset), 0.08);
  // The gait's 0.31 m step (observed 0.308-0.314 m): 0.27-0.35 m. On the
  // stair the foot landing on the 20 mm step touches down early (observed
  // 0.217 m), so that run may have one step outside the band.
  const bool stair = std::string(GetParam()) == "rabbit_stair20";
  int outside = 0;
  for (const auto& st : r.metrics["per_step"]) {
    const double len = st["length"].get<double>();
    outside += (len < 0.27 || len > 0.35) ? 1 : 0;
  }
  EXPECT_LE(outside, stair ? 1 : 0);
}

INSTANTIATE_TEST_SUITE_P(Rabbit, RabbitWalk,
                         ::testing::Values("rabbit_nominal", "rabbit_stair20", "rabbit_soft"));

}  // namespace
}  // namespace fivelink::harness::test
