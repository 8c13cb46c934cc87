// plant.robot / controller.believed_robot: a name under models/robots/ or a
// path (relative to the scenario file), checked when the scenario is read;
// the old plant.params / controller.believed_params still work.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string errorOf(const std::string& file, const std::string& text) {
  const std::string path = writeScenarioFile(file, text);
  try {
    loadScenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotKeys, NameDefaultsAndBelief) {
  const Scenario s = loadScenario(writeScenarioFile("robot_names.toml", "[plant]\nrobot = \"muwu2004\"\n"));
  EXPECT_EQ(s.plant.robot, "muwu2004");
  EXPECT_EQ(s.controller.believed_robot, "muwu2004");  // follows the plant
  EXPECT_EQ(s.plant.mjcf, "");                         // generated
  const Scenario d = loadScenario(writeScenarioFile("robot_default.toml", "[stop]\nduration = 0.1\n"));
  EXPECT_EQ(d.plant.robot, "dehghani");
}

TEST(RobotKeys, DeprecatedNamesStillWork) {
  const Scenario s = loadScenario(writeScenarioFile(
      "robot_alias.toml", "[plant]\nparams = \"muwu2004\"\n[controller]\nbelieved_params = \"dehghani\"\n"));
  EXPECT_EQ(s.plant.robot, "muwu2004");
  EXPECT_EQ(s.controller.believed_robot, "dehghani");
  EXPECT_THAT(errorOf("robot_both.toml", "[plant]\nparams = \"muwu2004\"\nrobot = \"dehghani\"\n"),
              AllOf(HasSubstr(":3: key 'plant.robot'"), HasSubstr("deprecated alias at"),
                    HasSubstr(":2: key 'plant.params'")));
}

TEST(RobotKeys, PathRelativeToTheScenarioAndErrors) {
  const fs::path dir = scratchDir("robot_path");
  fs::copy_file(sourcePath("models/robots/dehghani.toml"), dir / "mine.toml", fs::copy_options::overwrite_existing);
  std::ofstream(dir / "s.toml") << "[plant]\nrobot = \"mine.toml\"\n";
  const Scenario s = loadScenario((dir / "s.toml").string());
  EXPECT_EQ(s.plant.robot, (dir / "mine.toml").lexically_normal().string());
  EXPECT_THAT(errorOf("robot_unknown.toml", "[plant]\nrobot = \"atlas\"\n"),
              AllOf(HasSubstr(":2: key 'plant.robot'"), HasSubstr("unknown robot 'atlas'"), HasSubstr("dehghani")));
  EXPECT_THAT(errorOf("robot_missing.toml", "[plant]\nrobot = \"no/such.toml\"\n"),
              AllOf(HasSubstr(":2: key 'plant.robot'"), HasSubstr("robot file 'no/such.toml' does not exist")));
  // A bad value inside the robot file names that file's line and key.
  std::ofstream(dir / "bad.toml") << "format = 1\nname = \"bad\"\n[torso]\nmass = 0.0\n";
  std::ofstream(dir / "b.toml") << "[plant]\nrobot = \"bad.toml\"\n";
  try {
    loadScenario((dir / "b.toml").string());
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("b.toml:2: key 'plant.robot'"), HasSubstr("bad.toml:4: key 'torso.mass' = 0"),
                                HasSubstr("(0, 1000] (kg)")));
  }
}

}  // namespace
}  // namespace fivelink::harness::test
