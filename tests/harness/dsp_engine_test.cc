// Closed-loop test on the engine: the seed 000 sliding-mode
// controller tracks the 0.1 s walking double-support phase on the rigid
// muwu2004 MuJoCo plant, nominal and with the seed's model mismatch, and
// keeps both feet planted.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

struct DspNumbers {
  double x_h, y_h, theta3, slip_l, slip_r, lift_l, lift_r;
  bool fell;
};

DspNumbers runDsp(const std::string& file, const std::string& overrides = "") {
  const Scenario s = loadWithOverrides(sourcePath(file), overrides);
  const RunResult r = runQuiet(s);
  EXPECT_TRUE(r.error.empty()) << r.error;
  const nlohmann::json& m = r.metrics;
  DspNumbers n{m["max_abs_error"]["x_h"].get<double>(),  m["max_abs_error"]["y_h"].get<double>(),
               m["max_abs_error"]["theta3"].get<double>(), m["foot_slip_mm"]["left"].get<double>(),
               m["foot_slip_mm"]["right"].get<double>(),  m["foot_lift_mm"]["left"].get<double>(),
               m["foot_lift_mm"]["right"].get<double>(),  r.status != RunStatus::kCompleted};
  std::printf("%s %s [%s]: max |e| x_h %.3f mm, y_h %.3f mm, theta3 %.4f rad; slip L %.4f R %.4f mm; "
              "lift L %.4f R %.4f mm; %s\n",
              file.c_str(), overrides.c_str(), m["controller"].get<std::string>().c_str(), 1e3 * n.x_h,
              1e3 * n.y_h, n.theta3, n.slip_l, n.slip_r, n.lift_l, n.lift_r, toString(r.status));
  return n;
}

// Bounds: 2 mm hip, 0.01 rad torso, 1 mm foot slip
// and lift; the mismatch run gets twice those (a +40 % inertia, +10 %
// dimension model error is rejected by the switching term only up to its
// boundary layer). Observed (printed by runDsp): nominal 0.011/0.022 mm hip,
// <1e-4 rad torso, slip 0.12/0.20 mm, no lift; mismatch 0.018/0.35 mm hip,
// slip 0.15/0.20 mm, no lift. The bounds sit 6-100x above.
constexpr double kHipErr = 2e-3, kTorsoErr = 0.01, kFootMm = 1.0;

void expectWithin(const DspNumbers& n, double factor) {
  EXPECT_FALSE(n.fell);
  EXPECT_LT(n.x_h, factor * kHipErr);
  EXPECT_LT(n.y_h, factor * kHipErr);
  EXPECT_LT(n.theta3, factor * kTorsoErr);
  EXPECT_LT(n.slip_l, factor * kFootMm);
  EXPECT_LT(n.slip_r, factor * kFootMm);
  EXPECT_LT(n.lift_l, factor * kFootMm);
  EXPECT_LT(n.lift_r, factor * kFootMm);
}

TEST(DspOnEngine, NominalModelTracksAndKeepsFeetPlanted) {
  expectWithin(runDsp("scenarios/muwu_dsp_nominal.toml"), 1.0);
}

TEST(DspOnEngine, MismatchModelWithinTwiceTheNominalBounds) {
  expectWithin(runDsp("scenarios/muwu_dsp_mismatch.toml"), 2.0);
}

TEST(DspOnEngine, SlidingModeBeatsEquivalentControlUnderMismatch) {
  const DspNumbers smc = runDsp("scenarios/muwu_dsp_mismatch.toml");
  const DspNumbers eq = runDsp("scenarios/muwu_dsp_mismatch.toml", "controller.options.kind = \"equivalent\"");
  // Seed 000's claim: the switching term rejects the model error that the
  // equivalent (model-based) control alone leaves in the vertical hip motion.
  // Observed 0.35 mm (SMC) vs 3.58 mm (equivalent): a factor 10; demand 2.
  EXPECT_LT(smc.y_h, 0.5 * eq.y_h);
  EXPECT_FALSE(eq.fell);
}

}  // namespace
}  // namespace fivelink::harness::test

namespace fivelink::harness::test {
namespace {

// The soft plant (muwu2004 soft plant, b = 800, dt 0.25 ms) tracks too:
// observed 0.009/0.027 mm nominal and 0.018/0.36 mm mismatch, slip <= 0.22 mm.
TEST(DspOnEngine, SoftPlantWithinTheRigidBounds) {
  expectWithin(runDsp("scenarios/muwu_dsp_nominal_soft.toml"), 1.0);
  expectWithin(runDsp("scenarios/muwu_dsp_mismatch_soft.toml"), 2.0);
}

// Engine vs (12b) and the friction the DSP needs, away from contact events.
TEST(DspOnEngine, SteadyContactMatchesEquation12b) {
  const RunResult r = runQuiet(loadScenario(sourcePath("scenarios/muwu_dsp_nominal.toml")));
  ASSERT_TRUE(r.error.empty()) << r.error;
  const nlohmann::json& m = r.metrics;
  const nlohmann::json& f = m["force_engine_vs_analytic"];
  std::printf("force residual: median %.2f N, p99 %.1f N, max %.1f N, %d steps over 10 N of %d; "
              "steady needed mu %.3f, steady min Fn rear %.1f N\n",
              f["median_N"].get<double>(), f["p99_N"].get<double>(), f["max_N"].get<double>(),
              f["steps_over_10N"].get<int>(), f["steps_compared"].get<int>(),
              m["max_friction_ratio_steady"].get<double>(), m["min_normal_force_steady"]["right"].get<double>());
  // Median residual: observed 1.25 N (the 0.98 N weight of each foot, absent
  // from the massless-foot model, at 0.25 N histogram resolution); 3 N would
  // catch a frame or sign error (those give tens of N).
  EXPECT_LT(f["median_N"].get<double>(), 3.0);
  // The first step has no contact (feet placed at zero penetration).
  EXPECT_EQ(f["steps_without_contact"].get<int>(), 1);
  // Seed 000: mu > 0.4 suffices. Observed 0.20 in steady contact.
  EXPECT_LT(m["max_friction_ratio_steady"].get<double>(), 0.4);
  // (12b) predicts ~150 N on the rear foot; observed >= 133 N in steady contact.
  EXPECT_GT(m["min_normal_force_steady"]["right"].get<double>(), 100.0);
}

}  // namespace
}  // namespace fivelink::harness::test
