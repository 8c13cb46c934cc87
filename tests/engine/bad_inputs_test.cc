// Bad inputs give one clear error and never crash or exit the process.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/dynamics_crosscheck.h"
#include "engine_fixture.h"
#include "model/params.h"

namespace fivelink::testing {
namespace {

using engine::Plant;

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class BadInputTest : public EngineTest {};

TEST_F(BadInputTest, MissingMjcfNamesTheFile) {
  const std::string msg = messageOf([] { Plant p("/nonexistent/dir/robot.xml"); });
  EXPECT_NE(msg.find("/nonexistent/dir/robot.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST_F(BadInputTest, MalformedMjcfKeepsMujocoText) {
  const std::string path = writeTemp("fivelink_malformed.xml", "<mujoco><worldbody><body></mujoco>");
  const std::string msg = messageOf([&] { Plant p(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("XML"), std::string::npos) << msg;  // MuJoCo's "XML Error ..."
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;   // one line, though MuJoCo's text has several
  std::filesystem::remove(path);
}

TEST_F(BadInputTest, MjcfWithoutTheConventionNamesTheMissingJoint) {
  const std::string path = writeTemp(
      "fivelink_nojoint.xml",
      "<mujoco><worldbody><body name='torso'><joint name='root_x' type='slide' axis='1 0 0'/>"
      "<geom type='sphere' size='0.1'/></body></worldbody></mujoco>");
  const std::string msg = messageOf([&] { Plant p(path); });
  EXPECT_NE(msg.find("root_z"), std::string::npos) << msg;
  std::filesystem::remove(path);
}

TEST_F(BadInputTest, UnknownPlantNamesListAllowedValues) {
  const std::string a = messageOf([] { Plant::fromNamed("atlas", "rigid"); });
  EXPECT_NE(a.find("dehghani, muwu2004"), std::string::npos) << a;
  const std::string b = messageOf([] { Plant::fromNamed("dehghani", "squishy"); });
  EXPECT_NE(b.find("rigid, soft"), std::string::npos) << b;
  EXPECT_THROW(engine::runDynamicsCrossCheck("dehghani", 0, 1), std::invalid_argument);
}

TEST_F(BadInputTest, NanParameterIsRejected) {
  model::PhysicalParams p = model::namedParams("dehghani");
  p.leg[1].thigh.mass = NAN;
  const Plant plant = Plant::fromNamed("dehghani", "rigid");
  const std::string msg = messageOf([&] { engine::DynamicsCrossCheck c(plant, p); });
  EXPECT_NE(msg.find("right_thigh.mass"), std::string::npos) << msg;
  Plant edit = Plant::fromNamed("dehghani", "rigid");
  EXPECT_THROW(edit.scaleLink(engine::Link::kTorso, NAN, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(edit.scaleLink(engine::Link::kTorso, 1.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(edit.setFriction(NAN), std::invalid_argument);
}

TEST_F(BadInputTest, MujocoErrorThrowsInsteadOfExiting) {
  EXPECT_THROW(mju_error("deliberate test error"), engine::MujocoError);
}

TEST_F(BadInputTest, DivergenceIsReportedNotHidden) {
  Plant plant = Plant::fromNamed("dehghani", "rigid");
  plant.setContactsEnabled(false);
  // 1e9 N·m at the knees: |qacc| > 1e10, MuJoCo resets the data and counts BADQACC.
  plant.setJointTorques(model::Leg::kLeft, model::Vec5(0, 1e9, 0, 0, 1e9));
  plant.step(5);
  engine::WarningReport w = plant.warnings();
  EXPECT_GT(w.badqacc, 0) << w.describe();
  EXPECT_TRUE(w.diverged());
  EXPECT_THROW(plant.throwIfWarnings(), std::runtime_error);
  // A huge ctrl is caught before use (BADCTRL).
  plant.reset();
  EXPECT_FALSE(plant.warnings().any());
  plant.setJointTorques(model::Leg::kLeft, model::Vec5(0, 1e30, 0, 0, 0));
  plant.step(1);
  w = plant.warnings();
  EXPECT_GT(w.badctrl, 0) << w.describe();
  EXPECT_TRUE(w.diverged());
  // mju_warning text was recorded, not printed; do not let the fixture fail on it.
  warnings_at_start_ = engine::mujocoWarningCount();
}

}  // namespace
}  // namespace fivelink::testing
