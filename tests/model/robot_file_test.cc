// Robot files (models/robots/*.toml): the two robots carry the values of
// seed 000 / seed 002 Table 1, and every bad value is a one-line error with
// the file, the line, the key and the allowed range.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "model/robot_file.h"
#include "test_io.h"
#include "test_text.h"

namespace fivelink::model {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::AnyOf;
using ::testing::HasSubstr;

const fs::path kRobots = fs::path(FIVELINK_TEST_SOURCE_DIR) / "models/robots";

using fivelink::testing::replaced;
using fivelink::testing::slurp;
using fivelink::testing::writeText;

/// dehghani.toml with `from` replaced by `to`, written to a scratch file.
fs::path edited(const std::string& name, const std::string& from, const std::string& to) {
  const fs::path dir = fs::temp_directory_path() / ("fivelink-robot-tests-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return writeText(dir / (name + ".toml"), replaced(slurp(kRobots / "dehghani.toml"), from, to));
}

std::string errorOf(const fs::path& p) {
  try {
    loadRobotFile(p.string());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// 1-based line of the first occurrence of `text` in the file.
int lineOf(const fs::path& p, const std::string& text) {
  std::ifstream in(p);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(text) != std::string::npos) return n;
  return -1;
}

void expectLink(const LinkParams& p, double m, double l, double I, double c) {
  EXPECT_EQ(p.mass, m);
  EXPECT_EQ(p.length, l);
  EXPECT_EQ(p.inertia, I);
  EXPECT_EQ(p.com, c);
}

TEST(RobotFile, DehghaniIsSeed002Table1) {
  const RobotDescription r = loadRobot("dehghani");
  EXPECT_EQ(r.params.name, "dehghani");
  expectLink(r.params.torso, 9.0, 0.75, 0.422, 0.375);
  for (int k = 0; k < 2; ++k) {
    expectLink(r.params.leg[k].thigh, 2.0, 0.40, 0.027, 0.20);
    expectLink(r.params.leg[k].shank, 1.0, 0.50, 0.020, 0.25);
  }
  EXPECT_EQ(r.params.gravity, 9.81);
  EXPECT_EQ(r.foot.type, FootType::kPoint);
  EXPECT_FALSE(r.anklesActuated());
  EXPECT_EQ(r.rigid.timestep, 0.00025);
  EXPECT_EQ(r.soft.solref[0], -1456.0);
}

TEST(RobotFile, MuWu2004IsSeed000Table1) {
  const RobotDescription r = loadRobot("muwu2004");
  expectLink(r.params.torso, 14.79, 0.486, 3.30e-2, 0.282);
  for (int k = 0; k < 2; ++k) {
    expectLink(r.params.leg[k].thigh, 5.28, 0.302, 3.30e-2, 0.236);
    expectLink(r.params.leg[k].shank, 2.23, 0.332, 3.30e-2, 0.189);
  }
  EXPECT_EQ(r.foot.type, FootType::kFlat);
  EXPECT_TRUE(r.anklesActuated());
  EXPECT_EQ(r.foot.mass, 0.1);
  EXPECT_EQ(r.soft.solref[1], -800.0);
}

TEST(RobotFile, ComFromTheOtherEndIsConverted) {
  // thigh COM 0.20 from the hip = 0.20 from the knee for a 0.40 m thigh; use 0.15 from the hip.
  const fs::path p = edited("com_hip", "com = 0.20                    # m, mid-link (uniform rod)\ncom_from = \"knee\"",
                            "com = 0.15\ncom_from = \"hip\"");
  const RobotDescription r = loadRobotFile(p.string());
  EXPECT_DOUBLE_EQ(r.params.leg[0].thigh.com, 0.40 - 0.15);
}

TEST(RobotFile, OutOfRangeNamesFileLineKeyAndRange) {
  const fs::path p = edited("bad_mass", "mass = 2.0 ", "mass = -2.0 ");
  const std::string e = errorOf(p);
  EXPECT_THAT(e, AllOf(HasSubstr(p.string() + ":" + std::to_string(lineOf(p, "mass = -2.0")) + ": key 'thigh.mass'"),
                       HasSubstr("= -2 is outside (0, 1000] (kg)")));
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(RobotFile, ComBeyondTheLinkIsRejected) {
  const fs::path p = edited("bad_com", "com = 0.25 ", "com = 0.75 ");
  EXPECT_THAT(errorOf(p), AllOf(HasSubstr("key 'shank.com' = 0.75 is outside [0, 0.5]"),
                                HasSubstr(":" + std::to_string(lineOf(p, "com = 0.75")) + ":")));
}

TEST(RobotFile, UnknownKeyMissingKeyAndBadChoice) {
  EXPECT_THAT(errorOf(edited("typo", "inertia = 0.027", "inertial = 0.027")),
              AnyOf(HasSubstr("unknown key 'thigh.inertial'"), HasSubstr("missing key 'thigh.inertia'")));
  EXPECT_THAT(errorOf(edited("from", "com_from = \"ankle\"", "com_from = \"toe\"")),
              HasSubstr("key 'shank.com_from' = \"toe\" is not one of ankle, knee"));
  EXPECT_THAT(errorOf(edited("ankle", "joints = [\"hip\", \"knee\"]", "joints = [\"hip\", \"knee\", \"ankle\"]")),
              HasSubstr("key 'actuators.joints' lists ankle, which needs foot.type = \"flat\""));
}

TEST(RobotFile, NonZeroArmatureIsRejectedUntilTheModelCarriesIt) {
  const fs::path p = edited("armature", "armature = 0.0 ", "armature = 0.83 ");
  EXPECT_THAT(errorOf(p), AllOf(HasSubstr("key 'actuators.armature' = 0.83 is not supported"),
                                HasSubstr(":" + std::to_string(lineOf(p, "armature = 0.83")) + ":")));
}

TEST(RobotFile, UnknownNameListsTheKnownOnes) {
  try {
    robotFilePath("atlas");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("unknown robot 'atlas'"), HasSubstr("dehghani"), HasSubstr("muwu2004")));
  }
  EXPECT_EQ(robotFilePath("some/where.toml"), "some/where.toml");  // a path is used as written
}

TEST(RobotFile, AnExtraKeyIsRejectedWithItsLineAndTheAllowedKeys) {
  const fs::path p = edited("extra", "inertia = 0.027 ", "inertia = 0.027\ncolour = 3 ");
  EXPECT_THAT(errorOf(p), AllOf(HasSubstr("unknown key 'thigh.colour'"),
                                HasSubstr(":" + std::to_string(lineOf(p, "colour = 3")) + ":"),
                                HasSubstr("inertia")));
}

}  // namespace
}  // namespace fivelink::model
