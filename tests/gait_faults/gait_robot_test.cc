// A gait runs only on the robot it was designed for (docs/robots.md "A
// gait's robot"): `fivelink run` of a gait on another robot, or on its robot
// file edited since the design, exits 1 with one line naming both robots and
// the key for a deliberate mismatch, and writes no output folder; with
// controller.believed_robot set to the gait's robot the same plant runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fivelink_stderr.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSource = FIVELINK_TEST_SOURCE_DIR;

using fivelink::testing::fivelinkStderr;
using fivelink::testing::replaced;
using fivelink::testing::scratchText;

/// A short law (40) walk (0.1 s: the check comes before the first step) of
/// `gait` on `plant_robot`, with `extra` appended to [controller].
fs::path scenario(const std::string& tag, const std::string& plant_robot, const std::string& gait,
                  const std::string& extra = "") {
  return scratchText("gait_robot_" + tag + ".toml",
                   "[plant]\nrobot = \"" + plant_robot + "\"\n[controller]\ntype = \"law40\"\n" + extra +
                       "[initial]\ngait = \"" + gait + "\"\n[stop]\nduration = 0.1\n");
}

/// Exit 1, exactly one line, containing every string of `want`; no output folder.
void expectRefusedRun(const fs::path& scenario_file, const std::vector<std::string>& want, const std::string& tag) {
  const fs::path out = fivelink::testing::tempPath("gait_robot_" + tag + "_out");
  fs::remove_all(out);
  const auto r = fivelinkStderr("run '" + scenario_file.string() + "' --out '" + out.string() + "' --quiet", tag);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.err, StartsWith("fivelink: error: " + scenario_file.string() + ": key 'initial.gait': "));
  for (const std::string& w : want) EXPECT_THAT(r.err, HasSubstr(w));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused gait left an output folder " << out;
}

const std::string kDehghaniGait = kSource + "/models/gaits/dehghani_step035.json";

TEST(GaitRobot, GaitOnAnotherRobotIsRefusedNamingBoth) {
  expectRefusedRun(scenario("other", "rabbit", kDehghaniGait),
                   {"was designed for robot 'dehghani'", "not for robot 'rabbit'", "models/robots/rabbit.toml",
                    "set controller.believed_robot = \"", "models/robots/dehghani.toml\" and keep plant.robot"},
                   "other");
}

TEST(GaitRobot, GaitOnItsEditedRobotFileIsRefusedNamingBoth) {
  // A gait beside its own copy of the dehghani robot: accepted while the copy
  // has the designed values, refused once the torso is 20 % heavier.
  const std::string robot_text = fivelink::testing::slurp(kSource + "/models/robots/dehghani.toml");
  const fs::path robot = scratchText("gait_robot_mine.toml", robot_text);
  nlohmann::json gait = nlohmann::json::parse(fivelink::testing::slurp(kDehghaniGait));
  gait["robot"]["file"] = "gait_robot_mine.toml";  // relative to the gait file's folder
  const fs::path gait_file = scratchText("gait_robot_mine.json", gait.dump(2));

  const fs::path ok_out = fivelink::testing::tempPath("gait_robot_same_out");
  fs::remove_all(ok_out);
  const auto same = fivelinkStderr("run '" + scenario("same", robot.string(), gait_file.string()).string() +
                                   "' --out '" + ok_out.string() + "' --quiet",
                               "same");
  EXPECT_EQ(same.code, 0) << same.err;
  const auto analyzed = fivelinkStderr("gait analyze '" + gait_file.string() + "' --simulate 0", "same_analyze");
  EXPECT_EQ(analyzed.code, 0) << analyzed.err;

  const std::string torso = "mass = 9.0";
  ASSERT_NE(robot_text.find(torso), std::string::npos) << "dehghani.toml no longer has its torso mass line";
  scratchText("gait_robot_mine.toml", replaced(robot_text, torso, "mass = 10.8"));
  expectRefusedRun(scenario("edited", robot.string(), gait_file.string()),
                   {"was designed for robot 'dehghani' (", "gait_robot_mine.toml", "values changed since",
                    "(hash now fnv1a64:", "set controller.believed_robot"},
                   "edited");

  // `gait analyze` without --robot refuses too, in one line; --robot analyses it on purpose.
  const auto refused = fivelinkStderr("gait analyze '" + gait_file.string() + "' --simulate 0", "edited_analyze");
  EXPECT_EQ(refused.code, 1) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("values changed since"));
  EXPECT_THAT(refused.err, HasSubstr("give --robot FILE"));
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  const auto chosen =
      fivelinkStderr("gait analyze '" + gait_file.string() + "' --simulate 0 --robot '" + robot.string() + "'", "chosen");
  EXPECT_THAT(chosen.err, HasSubstr("gait analyze: note: "));
  EXPECT_THAT(chosen.err, HasSubstr("analysing it on --robot"));
}

TEST(GaitRobot, DeliberateMismatchRunsWithTheBelievedRobotSetToTheGaits) {
  // The plant is the 20 % heavier torso, the controller believes the gait's
  // robot: the mismatch experiment the error message points to.
  std::string text = fivelink::testing::slurp(kSource + "/models/robots/dehghani.toml");
  const fs::path heavy = scratchText("gait_robot_heavy.toml", replaced(text, "mass = 9.0", "mass = 10.8"));
  const fs::path out = fivelink::testing::tempPath("gait_robot_mismatch_out");
  fs::remove_all(out);
  const auto r = fivelinkStderr("run '" +
                                scenario("mismatch", heavy.string(), kDehghaniGait,
                                         "believed_robot = \"dehghani\"\n")
                                    .string() +
                                "' --out '" + out.string() + "' --quiet",
                            "mismatch");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

}  // namespace
