// The measured return map (gait/return_map_fit.h) and the audit of
// prediction against engine (harness/metrics/gait_audit.h) on the committed
// nominal walks: the rate b fitted to MuJoCo's ζ0 agrees with the gait's
// predicted slope (Δζ² for law (40), seed 002 eq. 18; δ²_zero for HZD)
// within the audit's rate band, |b − b_pred| ≤ 0.15 + 2 standard errors
// (docs/metrics.md: the fit's own uncertainty plus the linearisation over
// the transient), and every quantity of the audit is inside its band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

/// One run per committed scenario, shared by the tests below (25 steps each).
const RunResult& walked(const std::string& name) {
  static std::map<std::string, RunResult> runs;
  auto it = runs.find(name);
  if (it == runs.end())
    // law (40) without its analytic replay (not needed here); hzd has none.
    it = runs.emplace(name, runQuiet(loadWithOverrides(sourcePath("scenarios/" + name + ".toml"),
                                                       name.find("hzd") == std::string::npos
                                                           ? "controller.options.analytic_steps = 0\n"
                                                           : "")))
             .first;
  return it->second;
}

void printAudit(const std::string& name, const RunResult& r) {
  const gait::ReturnMapFit& f = r.walk->convergence;
  std::printf("%s: state %s, rate %.4f +- %.4f (predicted %.4f), fixed point %.5f +- %.2g, steps %d\n", name.c_str(),
              f.state.c_str(), f.rate.value_or(NAN), f.rate_se.value_or(NAN), r.walk->rate_predicted.value_or(NAN),
              f.fixed_point.value_or(NAN), f.fixed_point_se.value_or(NAN), f.steps_to_converge.value_or(-1));
  for (const AuditRow& row : r.audit->rows)
    std::printf("  %-20s predicted %10.4g measured %10.4g ratio %7.4f  %s\n", row.quantity.c_str(),
                row.predicted.value_or(NAN), row.measured.value_or(NAN), row.ratio.value_or(NAN), row.verdict.c_str());
}

class NominalWalk : public ::testing::TestWithParam<const char*> {};

// Observed: dehghani_nominal 0.798 +- 0.009 against Δζ² = 0.811; rabbit_hzd
// 0.763 +- 0.062 against δ²_zero = 0.680 (its start is on the fixed point:
// the transient is the engine's own 0.2 % offset, hence the larger error).
TEST_P(NominalWalk, MeasuredRateAgreesWithThePredictedOne) {
  const RunResult& r = walked(GetParam());
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.fall_detail << r.error;
  ASSERT_TRUE(r.walk && r.audit);
  printAudit(GetParam(), r);
  const gait::ReturnMapFit& f = r.walk->convergence;
  ASSERT_TRUE(f.rate && f.rate_se && r.walk->rate_predicted) << f.state << ": " << f.reason;
  EXPECT_EQ(f.state, "converging");
  EXPECT_GT(*f.rate, 0.0);
  EXPECT_LT(*f.rate, 1.0);
  EXPECT_LE(std::abs(*f.rate - *r.walk->rate_predicted), 0.15 + 2.0 * *f.rate_se);
  EXPECT_TRUE(f.steps_to_converge) << f.reason;
  EXPECT_TRUE(r.audit->predicted);
  EXPECT_TRUE(r.audit->analysis_failures.empty());
  const AuditRow& rate = r.audit->rows[3];
  EXPECT_EQ(rate.quantity, "rate");
  EXPECT_EQ(rate.verdict, "ok");
}

INSTANTIATE_TEST_SUITE_P(CommittedWalks, NominalWalk, ::testing::Values("dehghani_nominal", "rabbit_hzd"));

TEST(Audit, LawFortyNominalWalkIsInsideEveryBand) {
  const RunResult& r = walked("dehghani_nominal");
  ASSERT_TRUE(r.audit);
  for (const AuditRow& row : r.audit->rows) EXPECT_EQ(row.verdict, "ok") << row.quantity;
  EXPECT_EQ(auditWarning(*r.audit), "");
}

// HZD on RABBIT as committed: the analysis predicts a stance foot loaded
// with at least 210 N; on MuJoCo the stance foot leaves the ground for
// moments after the touchdowns (the input-output law's correction of the
// impact's transient), and the warning names it.
TEST(Audit, HzdStanceFootFarBelowItsPredictedLoadIsWarned) {
  const RunResult& r = walked("rabbit_hzd");
  ASSERT_TRUE(r.audit);
  const AuditRow* fn = nullptr;
  for (const AuditRow& row : r.audit->rows)
    if (row.quantity == "min_normal_force") fn = &row;
  ASSERT_TRUE(fn && fn->predicted && fn->measured && fn->ratio);
  EXPECT_GT(*fn->predicted, 200.0);
  EXPECT_LT(*fn->ratio, 0.2);
  EXPECT_EQ(fn->verdict, "outside");
  const std::string warning = auditWarning(*r.audit);
  EXPECT_NE(warning.find("min_normal_force"), std::string::npos) << warning;
  EXPECT_EQ(warning.find('\n'), std::string::npos) << "one line";
  // The summary carries it too.
  const nlohmann::json& a = r.metrics["audit"];
  EXPECT_EQ(a["quantities"]["min_normal_force"]["verdict"], "outside");
  EXPECT_NE(std::find(a["outside"].begin(), a["outside"].end(), "min_normal_force"), a["outside"].end());
}

// A controller with no gait analysis behind it says so: every quantity
// "no_prediction", and no warning.
TEST(Audit, AWalkWithoutAPredictionSaysSo) {
  WalkingResult w;
  w.steps.resize(3);
  const GaitAudit a = auditWalk(w, nullptr);
  EXPECT_FALSE(a.predicted);
  EXPECT_NE(a.analysis.find("no gait prediction"), std::string::npos);
  ASSERT_EQ(a.rows.size(), 8u);
  for (const AuditRow& row : a.rows) EXPECT_EQ(row.verdict, "no_prediction") << row.quantity;
  EXPECT_EQ(auditWarning(a), "");
}

}  // namespace
}  // namespace fivelink::harness::test
