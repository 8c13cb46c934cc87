// One representation of a gait report's unbounded or missing values in the
// text of `gait analyze`, its FAILED lines and its JSON (gait/report_value.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gait/timescale/gait_analysis.h"
#include "gait/hzd/hzd_report.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "gait/report_value.h"

namespace fivelink::gait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ReportValue, AnUnboundedRatioIsInfWithItsReasonEverywhere) {
  nlohmann::json j;
  putRatio(j, "max_friction_ratio", kInf);
  EXPECT_TRUE(j["max_friction_ratio"].is_null());
  EXPECT_EQ(j["max_friction_ratio_reason"], "unbounded: the normal force is <= 0 (the foot would lift off)");
  EXPECT_EQ(ratioText(j, "max_friction_ratio", "{:.4f}"), "inf (normal force <= 0)");
  EXPECT_EQ(ratioText(kInf, "{:.6g}"), "inf (normal force <= 0)");

  putRatio(j, "impact_friction_ratio", 0.25);
  EXPECT_EQ(j["impact_friction_ratio"], 0.25);
  EXPECT_FALSE(j.contains("impact_friction_ratio_reason"));
  EXPECT_EQ(ratioText(j, "impact_friction_ratio", "{:.4f}"), "0.2500");

  putRatio(j, "x", std::nan(""));
  EXPECT_TRUE(j["x"].is_null());
  EXPECT_EQ(j["x_reason"], "not computed: the gait has no periodic orbit");
  EXPECT_EQ(ratioText(j, "x", "{:.4f}"), "n/a (no periodic orbit)");
}

// The FAILED line, the text block and the JSON of an HZD analysis whose
// normal force reaches 0 say the same thing (the text printed "nan" while
// the FAILED line said "inf" and the JSON null).
TEST(ReportValue, HzdTextFailedLineAndJsonAgree) {
  HzdAnalysis a;
  a.stable = true;  // no fixed point: the map is not iterated
  a.max_friction_ratio = kInf;
  a.impact_friction_ratio = 0.3;
  a.min_normal_force = -2.0;
  const nlohmann::json j = hzdAnalysisJson(a, 1.0);
  EXPECT_TRUE(j["max_friction_ratio"].is_null());
  EXPECT_TRUE(j.contains("max_friction_ratio_reason"));
  const std::string text = hzdAnalysisText(j);
  EXPECT_NE(text.find("max |Ft|/Fn        inf (normal force <= 0)  impact |Lt|/Ln 0.3000"), std::string::npos)
      << text;
  bool failed_line = false;
  for (const auto& f : j["failures"])
    failed_line |= f.get<std::string>() == "slip: max |Ft|/Fn = inf (normal force <= 0) is not < mu = 1";
  EXPECT_TRUE(failed_line) << j["failures"].dump();
  GaitAnalysis g;
  g.max_friction_ratio = kInf;
  bool ts_line = false;
  for (const auto& f : gaitFailures(g, 1.0))
    ts_line |= f == "slip: max |Ft|/Fn = inf (normal force <= 0) is not < mu = 1";
  EXPECT_TRUE(ts_line);
}

}  // namespace
}  // namespace fivelink::gait
