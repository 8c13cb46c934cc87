// Poincaré map (seed 002 eqs. 18–22, 31) and the conditions the committed gait must meet (gait_analysis.h).
#include <gtest/gtest.h>

#include <cmath>

#include "gait/timescale/gait_design.h"
#include "gait/timescale/gait_report.h"
#include "gait/timescale/optimize.h"
#include "gait/gait_fixture.h"

namespace fivelink::gait {
namespace {

using testing::committed;

TEST(PoincareMap, FixedPointAndGeometricConvergence) {
  PoincareMap p;
  p.delta_zeta_sq = 0.5;
  p.phi2_1 = -10.0;
  p.phi2_max = 2.0;
  EXPECT_DOUBLE_EQ(p.fixedPoint(), 20.0);  // eq. (21): -10 / (0.5 - 1)
  EXPECT_DOUBLE_EQ(p.apply(20.0), 20.0);
  EXPECT_TRUE(p.stable());
  EXPECT_TRUE(p.inDomain(20.0));
  EXPECT_FALSE(p.inDomain(3.9));  // ζ² margin: 0.5·3.9 < 2
  const Convergence c = iterateMap(p, 10.0, 1e-2);
  ASSERT_TRUE(c.converged);
  // η error halves each step: √η within 1% of √20 needs |δη| < ~0.4, i.e. 10·0.5^k ≤ 0.4.
  EXPECT_EQ(c.steps, 5);
}

TEST(PoincareMap, ExpandingMapIsReportedUnstable) {
  PoincareMap p;
  p.delta_zeta_sq = 1.2;
  p.phi2_1 = 5.0;  // η* = 25 exists but repels
  p.phi2_max = 6.0;
  EXPECT_FALSE(p.stable());
  EXPECT_DOUBLE_EQ(p.fixedPoint(), 25.0);
  const Convergence c = iterateMap(p, 30.0, 1e-2, 50);
  EXPECT_FALSE(c.converged);
}

TEST(PoincareMap, ConstructedGaitWithDeltaZetaSqAboveOneIsUnstable) {
  // A gait through the Table 2 postures whose pre-impact velocity direction
  // (found offline by a seeded random search over decision vectors) raises the COM
  // at impact, so the impact gains angular momentum about the new foot.
  const model::FiveLinkModel m(model::namedParams("dehghani"));
  Eigen::Matrix<double, 11, 1> x;
  x << -0.187, 1.892, -1.541, 0.322, 1.011, 1.0, 0.120, -0.827, 1.173, 0.744, -1.229;
  const TimeScaleTrajectory t = trajectoryFromDecision(m, testing::table2().targets, x);
  const GaitAnalysis a = analyzeGait(m, t);
  EXPECT_GT(a.delta_zeta_sq, 1.0);
  EXPECT_FALSE(a.stable);
  const nlohmann::json j = analysisJson(a, 0.5);
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_FALSE(j["stable"].get<bool>());
  bool reported = false;
  for (const auto& f : j["failures"]) reported |= f.get<std::string>().rfind("unstable", 0) == 0;
  EXPECT_TRUE(reported) << j["failures"].dump();
}

TEST(CommittedGait, PassesEveryDoneWhenCondition) {
  const GaitAnalysis& a = committed().analysis;
  EXPECT_TRUE(gaitFailures(a, 0.5).empty());
  EXPECT_LT(a.delta_zeta_sq, 1.0);
  EXPECT_TRUE(a.eta_star_in_domain);
  EXPECT_GT(a.domain_margin, 0.0);
  EXPECT_LT(a.max_friction_ratio, 0.5);
  EXPECT_GT(a.min_normal_force, 0.0);
  EXPECT_GT(a.forward_margin, 0.0);
  EXPECT_GT(a.min_interior_clearance, 0.0);
  // Peak ≈ 5 cm at s = 1/2 (Table 2 and the seed's "nearly 50 mm"): within
  // 5 mm and one grid cell of 1/200.
  EXPECT_NEAR(a.peak_clearance, 0.05, 5e-3);
  EXPECT_NEAR(a.s_peak_clearance, 0.5, 0.0051);
  // The η-range [0.5η*, 1.5η*] is inside D_p, so steps-to-converge is defined.
  EXPECT_TRUE(a.map.inDomain(0.5 * a.eta_star));
  EXPECT_TRUE(a.map.inDomain(1.5 * a.eta_star));
  for (double f : {0.5, 1.5}) {
    const Convergence c = iterateMap(a.map, f * a.eta_star, 1e-2);
    EXPECT_TRUE(c.converged);
    EXPECT_FALSE(c.left_domain);
  }
}

TEST(CommittedGait, RecordedPredictionsMatchReanalysis) {
  // The file's record was written by the same analysis; coefficients are
  // stored with round-trip precision, so agreement is to round-off.
  const auto& g = committed();
  const auto& rec = g.file.record.at("predicted");
  EXPECT_NEAR(rec.at("eta_star").get<double>(), g.analysis.eta_star, 1e-9 * g.analysis.eta_star);
  EXPECT_NEAR(rec.at("delta_zeta_sq").get<double>(), g.analysis.delta_zeta_sq, 1e-12);
}

TEST(Optimizer, IsDeterministicForAShortRun) {
  // Two short identical runs (20 SLSQP evaluations) give bit-identical gaits.
  const model::FiveLinkModel m(model::namedParams("dehghani"));
  OptimizeOptions o = testing::table2Options();
  o.max_evals = 20;
  const OptimizeResult r1 = optimizeGait(m, o);
  const OptimizeResult r2 = optimizeGait(m, o);
  EXPECT_EQ(r1.x, r2.x);
  EXPECT_EQ(r1.trajectory.coeffs(), r2.trajectory.coeffs());
}

TEST(Optimizer, FullRunReproducesTheCommittedGait) {
  // The whole design takes ~0.6 s. The committed file must be what the code
  // produces now (regenerate it with `fivelink gait optimize` if the model
  // changes). Same code, same machine: bit-identical; 1e-6 rad allows for
  // other compilers/flags changing round-off along the SLSQP path.
  const GaitDesign d = designGait("dehghani", testing::table2Options());
  const Coeffs diff = d.file.trajectory.coeffs() - committed().file.trajectory.coeffs();
  EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(gaitFailures(d.analysis, 0.5).empty());
  EXPECT_LT(d.solver.seconds, 60.0);
}

TEST(Optimizer, RabbitRunReproducesTheCommittedRabbitGait) {
  // models/gaits/rabbit_step031.json is `gait optimize --robot rabbit
  // --postures models/gaits/rabbit_postures.toml --mu 0.6` (models/gaits/README.md):
  // the same design on another robot and posture file. Tolerance as above.
  OptimizeOptions o;
  o.postures = loadPostureSpec(std::string(FIVELINK_TEST_SOURCE_DIR) + "/models/gaits/rabbit_postures.toml");
  o.mu = 0.6;
  const GaitDesign d = designGait("rabbit", o);
  const GaitFile g = loadGaitFile(std::string(FIVELINK_TEST_SOURCE_DIR) + "/models/gaits/rabbit_step031.json");
  EXPECT_EQ(g.robot.name, "rabbit");
  EXPECT_EQ(g.robot.hash, d.file.robot.hash);
  const Coeffs diff = d.file.trajectory.coeffs() - g.trajectory.coeffs();
  EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-6);
  // The acceptance of `gait analyze`: stable, eta* inside the domain, needed
  // mu (single support and the impact impulse) <= 0.6, clearance > 0.
  EXPECT_TRUE(gaitFailures(d.analysis, 0.6).empty());
  EXPECT_LT(d.analysis.delta_zeta_sq, 1.0);
  EXPECT_GT(d.analysis.min_interior_clearance, 0.0);
}

}  // namespace
}  // namespace fivelink::gait
