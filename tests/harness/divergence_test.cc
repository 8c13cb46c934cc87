// A run that makes MuJoCo diverge ends with a one-line error at the time of
// the diverging step. MuJoCo 2.2 resets the simulation data (and its time) on BADQACC, so
// the time must be taken before the step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

TEST(Divergence, ReportsTheStepTimeNotTheResetTime) {
  // The rigid plant with a 1e14 motor gear: the posture controller's first
  // torques give a non-finite acceleration within two 0.25 ms steps.
  std::ifstream in(sourcePath("tests/fixtures/mjcf/dehghani_rigid.xml"));
  std::stringstream xml;
  xml << in.rdbuf();
  std::string text = xml.str();
  const std::string gear = "<motor gear=\"1\"";
  ASSERT_NE(text.find(gear), std::string::npos);
  text.replace(text.find(gear), gear.size(), "<motor gear=\"1e14\"");
  const fs::path mjcf = scratchDir("divergence") / "huge_gear.xml";
  std::ofstream(mjcf) << text;
  const Scenario s = loadScenario(writeScenarioFile(
      "divergence.toml", "name = \"div\"\n[plant]\nrobot = \"dehghani\"\nmjcf = \"" + mjcf.string() +
                             "\"\n[controller]\ntype = \"posture_ct\"\n[stop]\nduration = 0.5\n"));
  const RunResult r = runQuiet(s);
  EXPECT_EQ(r.status, RunStatus::kDiverged);
  EXPECT_EQ(r.fall_category, FallCategory::kNone);
  EXPECT_THAT(r.error, ::testing::HasSubstr("MuJoCo diverged: BADQACC"));
  EXPECT_EQ(r.error.find('\n'), std::string::npos) << "one line";
  // Observed at the 2nd step (t = 0.5 ms); reset data would say t = 0.
  EXPECT_GT(r.duration_s, 0.0);
  EXPECT_LT(r.duration_s, 0.01);
  EXPECT_THAT(r.error, ::testing::HasSubstr(fmt::format("t = {:.4f} s", r.duration_s)));
}

}  // namespace
}  // namespace fivelink::harness::test
