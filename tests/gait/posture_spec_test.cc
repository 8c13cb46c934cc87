// Posture files (gait/posture_spec.h): Table 2 read from the one file that
// holds it, strict keys with line numbers, bounds, reach, step scaling; the
// optimiser with free postures stays inside the bounds.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "config/toml_reader.h"
#include "gait/timescale/optimize.h"
#include "gait/posture_spec.h"
#include "gait_fixture.h"
#include "model/five_link_model.h"
#include "model/params.h"

namespace fivelink::gait {
namespace {

std::string postureErrorOf(const std::string& text) {
  try {
    parsePostureSpec(config::parseTomlText(text, "p.toml"), "p.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(step_length = 0.35
[mid]
hip = [0.0, 0.87]
swing_heel = [0.0, 0.05]
torso = 0.0
[end]
hip = [0.17, 0.86]
torso = 0.0
[free.mid]
hip_x = [-0.05, 0.10]
hip_y = [0.78, 0.88]
swing_heel_x = [-0.10, 0.10]
swing_heel_y = [0.03, 0.10]
torso = [-0.2, 0.2]
[free.end]
hip_x = [0.12, 0.22]
hip_y = [0.78, 0.865]
torso = [-0.2, 0.2]
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kGood;
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(PostureSpec, Table2FileHoldsTheSeedRows) {
  const PostureSpec& s = testing::table2();
  EXPECT_EQ(s.step_length, 0.35);
  EXPECT_EQ(s.targets.mid.hip, Vec2(0.0, 0.87));
  EXPECT_EQ(s.targets.mid.swing_heel, Vec2(0.0, 0.05));
  EXPECT_EQ(s.targets.end.hip, Vec2(0.17, 0.86));
  EXPECT_EQ(s.targets.end.swing_heel, Vec2(0.35, 0.0));
  EXPECT_EQ(s.targets.mid.torso, 0.0);
  // The committed file and the inline copy above agree.
  EXPECT_EQ(parsePostureSpec(config::parseTomlText(kGood, "p.toml"), "p.toml").coords(), s.coords());
  const model::FiveLinkModel m(model::namedParams("dehghani"));
  EXPECT_NO_THROW(s.checkReach(m.chain(model::Leg::kLeft)));
}

TEST(PostureSpec, AtStepScalesTheEndHipLikeTheSeedGeneralisation) {
  const PostureSpec s = testing::table2().atStep(0.40);
  EXPECT_DOUBLE_EQ(s.targets.end.hip.x(), 0.17 * 0.40 / 0.35);
  EXPECT_EQ(s.targets.end.swing_heel, Vec2(0.40, 0.0));
  EXPECT_DOUBLE_EQ(s.bounds[static_cast<int>(PostureCoord::kEndHipX)].hi, 0.22 * 0.40 / 0.35);
  EXPECT_THROW(testing::table2().atStep(0.7), std::invalid_argument);
}

TEST(PostureSpec, BadKeysNameFileLineKeyAndRange) {
  EXPECT_EQ(postureErrorOf(kGood), "");
  EXPECT_EQ(postureErrorOf(replaced("step_length = 0.35", "step_length = 0.9")),
            "p.toml:1: key 'step_length' = 0.9 is outside [0.001, 0.6] m");
  EXPECT_EQ(postureErrorOf(replaced("hip = [0.17, 0.86]", "hip = [0.17]")),
            "p.toml:7: key 'end.hip' must be an array of 2 numbers");
  EXPECT_EQ(postureErrorOf(replaced("torso = 0.0\n[free.mid]", "torso = 0.0\nknee = 1.0\n[free.mid]")),
            "p.toml:9: unknown key 'end.knee' (allowed: hip, torso)");
  EXPECT_EQ(postureErrorOf(replaced("hip_y = [0.78, 0.865]", "hip_y = [0.87, 0.80]")),
            "p.toml:17: key 'free.end.hip_y' = [0.87, 0.8]: lo must be <= hi");
  EXPECT_EQ(postureErrorOf(replaced("hip_x = [0.12, 0.22]", "hip_x = [0.18, 0.22]")),
            "p.toml:16: key 'free.end.hip_x' = [0.18, 0.22] must contain the fixed value 0.17");
  EXPECT_NE(postureErrorOf(replaced("[free.end]\nhip_x = [0.12, 0.22]\n", "[free.end]\n")).find("missing key 'free.end.hip_x'"),
            std::string::npos);
}

TEST(PostureSpec, BoxesOutOfReachAreRejected) {
  const PostureSpec s = parsePostureSpec(config::parseTomlText(replaced("hip_y = [0.78, 0.88]", "hip_y = [0.78, 0.95]"), "p.toml"), "p.toml");
  const model::FiveLinkModel m(model::namedParams("dehghani"));  // leg 0.9 m
  try {
    s.checkReach(m.chain(model::Leg::kLeft));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reach outside the leg"), std::string::npos) << e.what();
  }
}

TEST(FreePostures, ShortRunStaysInsideTheBoundsAndReportsThem) {
  // 30 SLSQP evaluations of the 19-variable problem: the posture coordinates
  // are box-bounded in NLopt, so every iterate (and the result) is inside.
  const model::FiveLinkModel m(model::namedParams("dehghani"));
  OptimizeOptions o = testing::table2Options();
  o.free_postures = true;
  o.max_evals = 30;
  const OptimizeResult r = optimizeGait(m, o);
  ASSERT_EQ(r.x.size(), decisionSize(true));
  const auto p = r.x.tail<kPostureCoords>();
  for (int i = 0; i < kPostureCoords; ++i) {
    EXPECT_GE(p(i), o.postures.bounds[i].lo) << postureBoundKey(static_cast<PostureCoord>(i));
    EXPECT_LE(p(i), o.postures.bounds[i].hi) << postureBoundKey(static_cast<PostureCoord>(i));
  }
  EXPECT_EQ(r.targets.end.swing_heel, Vec2(0.35, 0.0));
  EXPECT_DOUBLE_EQ(r.targets.end.hip.x(), p(static_cast<int>(PostureCoord::kEndHipX)));
  // Fixed postures: the result's targets are the file's.
  o.free_postures = false;
  o.max_evals = 5;
  EXPECT_EQ(optimizeGait(m, o).targets.end.hip, o.postures.targets.end.hip);
}

}  // namespace
}  // namespace fivelink::gait
