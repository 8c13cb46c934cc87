// The leaves a disturbance kind declares for summary.json's "applied":
// writing the summary refuses a leaf its kind did not declare (or an entry
// of a kind that is not registered), and registration refuses a leaf without
// a name or a meaning, one declared twice, or a name another kind declares
// in another unit. The runs that prove every built-in kind writes exactly
// its declared leaves are in tests/harness/output_schema_test.cc.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "harness/config/disturbance_kind.h"
#include "harness/output/summary_json.h"

namespace fivelink::harness::test {
namespace {

/// The summary of a run that did nothing but hold `record`.
RunSummary withRecord(const DisturbanceRecord& record) {
  RunSummary r;
  r.name = "applied_leaves";
  r.disturbances = {record};
  return r;
}

std::string summaryErrorOf(const DisturbanceRecord& record) {
  try {
    (void)summaryJson(withRecord(record));
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "written";
}

TEST(AppliedLeaves, DeclaredLeavesAreWrittenAsGiven) {
  const DisturbanceRecord d{"torque_limit", "cap", {{"limit", 5.0}}, {{"joint_steps_clipped", 12.0}}};
  const nlohmann::json j = summaryJson(withRecord(d));
  ASSERT_EQ(j["disturbances"].size(), 1u);
  EXPECT_EQ(j["disturbances"][0]["applied"], nlohmann::json({{"joint_steps_clipped", 12.0}}));
  EXPECT_EQ(j["disturbances"][0]["keys"], nlohmann::json({{"limit", 5.0}}));
}

TEST(AppliedLeaves, AnUndeclaredLeafIsRefusedNamingFileKindAndLeaf) {
  EXPECT_EQ(summaryErrorOf({"push", "shove", {}, {{"started_at_s", 1.0}, {"kick_Ns", 2.0}}}),
            "disturbance_push.cc: disturbance kind 'push' writes applied leaf 'kick_Ns', which it does not declare");
  // A kind that declares none refuses any.
  EXPECT_EQ(summaryErrorOf({"motor_lag", "lag", {}, {{"lag_s", 0.1}}}),
            "disturbance_actuation.cc: disturbance kind 'motor_lag' writes applied leaf 'lag_s', which it does not "
            "declare");
  EXPECT_EQ(summaryErrorOf({"gust", "g", {}, {}}),
            "summary: disturbance 'g' has kind 'gust', which is not registered");
}

std::string registrationErrorOf(std::vector<DisturbanceLeaf> applied) {
  DisturbanceKind k{.kind = "gust", .family = "push", .summary = "s", .meaning = "m"};
  k.applied = std::move(applied);
  k.source_file = "gust.cc";
  try {
    registerDisturbanceKind(std::move(k));
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "registered";
}

TEST(AppliedLeaves, BadDeclarationsAreRefusedWhereTheKindRegisters) {
  EXPECT_EQ(registrationErrorOf({{"peak_N", "N", ""}}),
            "gust.cc: disturbance kind 'gust', applied leaf 'peak_N': a leaf needs a meaning (schema.json)");
  EXPECT_EQ(registrationErrorOf({{"peak.N", "N", "peak"}}),
            "gust.cc: disturbance kind 'gust', applied leaf 'peak.N': a leaf needs a name without '.', '[' or ']'");
  EXPECT_EQ(registrationErrorOf({{"peak_N", "N", "peak"}, {"peak_N", "N", "again"}}),
            "gust.cc: disturbance kind 'gust', applied leaf 'peak_N': declared twice");
  // push declares impulse_x_Ns in N·s: schema.json has one unit per leaf name.
  EXPECT_EQ(registrationErrorOf({{"impulse_x_Ns", "N", "impulse"}}),
            "gust.cc: disturbance kind 'gust', applied leaf 'impulse_x_Ns': unit 'N', but kind 'push' "
            "(disturbance_push.cc) declares it in 'N·s' (one unit per leaf name)");
  EXPECT_EQ(findDisturbanceKind("gust"), nullptr);
}

}  // namespace
}  // namespace fivelink::harness::test
