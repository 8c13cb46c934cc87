// Analytic closed loop: the TRUE model's
// constrained dynamics (KKT form of seed 000 (2), RK4, dt = 0.1 ms) under
// each controller, nominal and with the seed §IV mismatch.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "controllers/dsp/dsp_analytic_loop.h"
#include "controllers/dsp/dsp_factory.h"
#include "model/dsp_fixtures.h"

namespace fivelink {
namespace {

using controllers::DspRunMetrics;
namespace ft = fivelink::testing;

DspRunMetrics run(const std::string& kind, const model::DspModel& est, const char* ref_name,
                  bool load_sharing, double dt = 1e-4, bool zero_ankle = false) {
  const model::DspModel truth = ft::muwuDsp();
  controllers::DspControllerConfig cfg;
  cfg.load_sharing.enabled = load_sharing;
  cfg.load_sharing.zero_lead_ankle = zero_ankle;
  const auto ctrl = controllers::makeDspController(kind, est, cfg);
  const auto ref = gait::makeDspReference(ref_name);
  controllers::DspAnalyticLoopOptions opt;
  opt.record_every = 0;
  opt.dt = dt;
  const DspRunMetrics m = controllers::runDspAnalyticLoop(truth, *ctrl, *ref, opt).metrics;
  fmt::print(
      "{:10s} {:9s} {:3s} max|e| = [{:.2e} m, {:.2e} m, {:.2e} rad]  rms = [{:.2e}, {:.2e}, "
      "{:.2e}]  min Fn lead/rear = {:.1f}/{:.1f} N  mu = {:.3f}  max|tau| = {:.0f} N*m  "
      "chatter = {:.3g} N*m/s  lead CoP {:.3f} m\n",
      ref_name, kind, load_sharing ? (zero_ankle ? "LS0" : "LS") : "pi", m.max_abs_error(0), m.max_abs_error(1),
      m.max_abs_error(2), m.rms_error(0), m.rms_error(1), m.rms_error(2), m.min_normal_force_lead,
      m.min_normal_force_rear, m.max_friction_ratio, m.max_abs_torque.maxCoeff(), m.chattering,
      m.max_lead_cop_offset);
  return m;
}

double posErr(const DspRunMetrics& m) { return std::max(m.max_abs_error(0), m.max_abs_error(1)); }

// Param: false = seed's Ĉ⁻ distribution, true = null-space load sharing.
class DspClosedLoop : public ::testing::TestWithParam<bool> {};

// Nominal SMC (seed 000 (14)-(21)) < 2 mm on x_h, y_h and
// < 0.01 rad on θ3 over the 0.1 s DSP.
TEST_P(DspClosedLoop, NominalTracking) {
  const model::DspModel est = ft::muwuDsp();
  const bool ls = GetParam();
  const DspRunMetrics smc = run("smc_tanh", est, "step", ls);
  EXPECT_LT(posErr(smc), 2e-3);
  EXPECT_LT(smc.max_abs_error(2), 0.01);
  // Regression bound: exact model, so only the ZOH/RK4 residual (observed 2.5e-7).
  EXPECT_LT(smc.max_abs_error.maxCoeff(), 5e-6);
  // RK4 + Baumgarte keep the feet on their points (observed 5e-14 m).
  EXPECT_LT(smc.max_constraint_violation, 1e-9);
  // Other controllers: observed max|e| 1e-5 (equivalent), 7e-5 (sgn: ZOH
  // chattering at 10 kHz), 2e-6 (joint PD).
  EXPECT_LT(run("equivalent", est, "step", ls).max_abs_error.maxCoeff(), 1e-4);
  EXPECT_LT(run("smc_sgn", est, "step", ls).max_abs_error.maxCoeff(), 1e-3);
  EXPECT_LT(run("joint_pd", est, "step", ls).max_abs_error.maxCoeff(), 1e-4);
  // The 3 s regulation reference, nominal (observed 1.4e-7).
  EXPECT_LT(run("smc_tanh", est, "regulation", ls).max_abs_error.maxCoeff(), 5e-6);
}

// Under seed 000 §IV mismatch (inertia +40 %, dimensions +10 %) SMC stays within
// twice the nominal bounds (4 mm, 0.02 rad) and below equivalent control alone.
TEST_P(DspClosedLoop, MismatchSmcRobustAndBeatsEquivalentControl) {
  const model::DspModel est = ft::muwuDsp(ft::uniformMismatch(0.4, 0.1));
  const bool ls = GetParam();
  for (const char* ref : {"step", "regulation"}) {
    const DspRunMetrics smc = run("smc_tanh", est, ref, ls);
    const DspRunMetrics eq = run("equivalent", est, ref, ls);
    const DspRunMetrics sgn = run("smc_sgn", est, ref, ls);
    run("joint_pd", est, ref, ls);  // reported only: fights the constraint (see report)
    EXPECT_LT(posErr(smc), 4e-3) << ref;
    EXPECT_LT(smc.max_abs_error(2), 0.02) << ref;
    EXPECT_LT(posErr(sgn), 4e-3) << ref;
    EXPECT_LT(sgn.max_abs_error(2), 0.02) << ref;
    // Observed: SMC 0.34 mm / 3.4e-5 rad vs equivalent 3.5 mm / 9.4e-4 rad
    // (step); 0.26 mm vs 4.5 mm (regulation). Require at least a factor 3.
    EXPECT_LT(3.0 * posErr(smc), posErr(eq)) << ref;
    EXPECT_LT(3.0 * smc.max_abs_error(2), eq.max_abs_error(2)) << ref;
    // tanh removes the chattering of sgn (observed ~2e3 vs ~1e7 N·m/s).
    EXPECT_LT(100.0 * smc.chattering, sgn.chattering) << ref;
  }
}

// At an engine-like control rate of 1 kHz (ZOH 1 ms) the tanh law with the
// default ε still holds the mismatch bounds (observed 0.34 mm, 3.7e-5 rad;
// at 2 ms the θ3 boundary layer starts to chatter, see the report).
TEST_P(DspClosedLoop, MismatchAtOneKilohertz) {
  const model::DspModel est = ft::muwuDsp(ft::uniformMismatch(0.4, 0.1));
  const DspRunMetrics smc = run("smc_tanh", est, "step", GetParam(), 1e-3);
  EXPECT_LT(posErr(smc), 4e-3);
  EXPECT_LT(smc.max_abs_error(2), 0.02);
  // Smooth torques (observed 3e3 N·m/s vs 6e5 for sgn at this rate).
  EXPECT_LT(smc.chattering, 3e4);
}

INSTANTIATE_TEST_SUITE_P(Distribution, DspClosedLoop, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "LoadSharing" : "SeedPinv"; });

// Constraint forces along the nominal run (λ from the KKT solve, which
// equals (12b), see DspModelTest.ReducedModelMatchesKkt): minimum normal
// force and the friction coefficient the run needs.
TEST(DspContactForces, NominalNeededFriction) {
  const model::DspModel est = ft::muwuDsp();
  // Seed distribution Ĉ⁻: T − Ĥ of minimum norm, i.e. T ≈ Ĥ, the torques of a
  // chain pinned at the leading foot alone; λ is whatever is left over. The
  // rear foot carries little load and needs a large μ (observed min F_n
  // 24 N, μ 2.3 on the step; F_n −22 N, a lift-off, on the regulation).
  const DspRunMetrics pi_step = run("smc_tanh", est, "step", false);
  const DspRunMetrics pi_reg = run("smc_tanh", est, "regulation", false);
  EXPECT_GT(pi_step.max_friction_ratio, 1.0);
  EXPECT_LT(pi_reg.min_normal_force_rear, 0.0);
  // Load sharing: both feet push along the total ground force; observed μ
  // 0.31 (step), 0.27 (regulation) and min F_n ≥ 106 N: the seed's "μ > 0.4
  // suffices" holds with it.
  for (const char* ref : {"step", "regulation"}) {
    const DspRunMetrics ls = run("smc_tanh", est, ref, true);
    EXPECT_LT(ls.max_friction_ratio, 0.4) << ref;
    EXPECT_GT(std::min(ls.min_normal_force_lead, ls.min_normal_force_rear), 50.0) << ref;
    // Equal friction ratios at both feet (parallel forces), observed equal to 1e-3.
    EXPECT_NEAR(ls.max_friction_ratio_lead, ls.max_friction_ratio_rear, 0.01) << ref;
    // Zero-ankle load sharing: same μ (observed 0.31, 0.27), no ankle torque,
    // min F_n 109 N (step), 47 N (regulation); the static share needs the
    // leading foot's CoP up to 0.29 m from the ankle.
    const DspRunMetrics z = run("smc_tanh", est, ref, true, 1e-4, true);
    EXPECT_LT(z.max_friction_ratio, 0.4) << ref;
    EXPECT_GT(std::min(z.min_normal_force_lead, z.min_normal_force_rear), 20.0) << ref;
    EXPECT_LT(z.max_lead_cop_offset, 1e-6) << ref;
    EXPECT_GT(pi_reg.max_lead_cop_offset, 0.2);  // seed distribution: 0.46 m
  }
}

}  // namespace
}  // namespace fivelink
