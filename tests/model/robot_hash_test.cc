// A robot's hash (model/robot_hash.h) is its identity by content: the same
// values written another way give the same hash, any changed model value a
// different one, and plant-only values are left out.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "model/robot_hash.h"
#include "test_io.h"
#include "test_text.h"

namespace fivelink::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kRobotDir = fs::path(FIVELINK_TEST_SOURCE_DIR) / "models/robots";

using fivelink::testing::replaced;
using fivelink::testing::slurp;
using fivelink::testing::writeText;

/// The hash of a robot file with `text`, written to a scratch file.
std::string hashOf(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("fivelink-robot-hash-tests-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return robotHash(loadRobotFile(writeText(dir / (name + ".toml"), text).string()));
}

const std::string& dehghaniText() {
  static const std::string t = slurp(kRobotDir / "dehghani.toml");
  return t;
}

const std::string& dehghaniHash() {
  static const std::string h = robotHash(loadRobotFile((kRobotDir / "dehghani.toml").string()));
  return h;
}

TEST(RobotHash, IsFnv1a64InHex) {
  EXPECT_TRUE(std::regex_match(dehghaniHash(), std::regex("fnv1a64:[0-9a-f]{16}"))) << dehghaniHash();
}

TEST(RobotHash, CanonicalTextHoldsTheModelValuesInShortestForm) {
  const std::string t = robotHashText(loadRobotFile((kRobotDir / "dehghani.toml").string()));
  EXPECT_THAT(t, HasSubstr("gravity = 9.81\n"));
  EXPECT_THAT(t, HasSubstr("torso.mass = 9\n"));        // written 9.0 in the file
  EXPECT_THAT(t, HasSubstr("left_thigh.inertia = 0.027\n"));
  EXPECT_THAT(t, HasSubstr("foot.type = point\n"));
  EXPECT_THAT(t, HasSubstr("actuators.joints = hip,knee\n"));
  EXPECT_THAT(t, ::testing::Not(HasSubstr("capsule")));
}

TEST(RobotHash, SameValuesWrittenAnotherWayHaveTheSameHash) {
  std::string t = std::regex_replace(dehghaniText(), std::regex("[ ]*#[^\n]*"), "");  // no comments
  t = replaced(t, "mass = 9.0", "mass = 9");
  t = replaced(t, "com = 0.20\ncom_from = \"knee\"", "com = 0.2\ncom_from = \"hip\"");  // 0.4 - 0.2 = 0.2 exactly
  t = replaced(t, "joints = [\"hip\", \"knee\"]", "joints = [\"knee\", \"hip\"]");
  EXPECT_EQ(hashOf("reworded", t), dehghaniHash());
}

TEST(RobotHash, PlantOnlyValuesDoNotChangeIt) {
  std::string t = replaced(dehghaniText(), "capsule_radius = 0.035", "capsule_radius = 0.05");
  t = replaced(t, "radius = 0.005", "radius = 0.008");
  t = replaced(t, "name = \"dehghani\"", "name = \"dehghani_copy\"");
  EXPECT_EQ(hashOf("plant_only", t), dehghaniHash());
}

TEST(RobotHash, EveryChangedModelValueChangesIt) {
  const std::pair<const char*, const char*> edits[] = {
      {"mass = 9.0", "mass = 9.000000000000002"},  // the next double after 9
      {"gravity = 9.81", "gravity = 9.80665"},
      {"length = 0.40", "length = 0.41"},
      {"inertia = 0.020", "inertia = 0.021"},
      {"com = 0.375", "com = 0.37"}};
  int k = 0;
  for (const auto& [from, to] : edits)
    EXPECT_NE(hashOf("edit" + std::to_string(k++), replaced(dehghaniText(), from, to)), dehghaniHash())
        << from << " -> " << to;
}

TEST(RobotHash, TheRobotsOfTheDataRootDiffer) {
  const std::string r = robotHash(loadRobotFile((kRobotDir / "rabbit.toml").string()));
  const std::string m = robotHash(loadRobotFile((kRobotDir / "muwu2004.toml").string()));
  EXPECT_NE(r, dehghaniHash());
  EXPECT_NE(m, dehghaniHash());
  EXPECT_NE(r, m);
}

}  // namespace
}  // namespace fivelink::model
