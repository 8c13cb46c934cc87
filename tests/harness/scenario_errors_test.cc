// Bad scenario input: every error is one line naming the file, the
// line of the offending value (FILE:LINE), the dotted key and the allowed
// range or values. Parser errors come from loadScenario/parseScenario;
// builder errors (controller type, controller options, reference duration)
// from runScenario, i.e. Session construction. Also setKey on dotted keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

/// Writes `text` to a scratch file and returns {path, loadScenario error}.
std::pair<std::string, std::string> loadError(const std::string& file, const std::string& text) {
  const std::string path = writeScenarioFile(file, text);
  return {path, scenarioErrorOf([&] { loadScenario(path); })};
}

/// Same, but the file parses and the error is raised when the run is built.
std::pair<std::string, std::string> runError(const std::string& file, const std::string& text) {
  const std::string path = writeScenarioFile(file, text);
  const Scenario s = loadScenario(path);  // must parse: the error is the builder's
  return {path, scenarioErrorOf([&] { runQuiet(s); })};
}

/// The error of loading and then running `text`, whichever stage throws.
std::pair<std::string, std::string> anyStageError(const std::string& file, const std::string& text) {
  const std::string path = writeScenarioFile(file, text);
  return {path, scenarioErrorOf([&] {
            const Scenario s = loadScenario(path);
            runQuiet(s);
          })};
}

// ---- parser errors -------------------------------------------------------

TEST(ScenarioErrors, UnknownTopLevelKeyNamesFileAndKey) {
  const auto [path, msg] = loadError("unknown_top.toml",
                                     "name = \"t\"\n"          // 1
                                     "durationn = 3.0\n");     // 2
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("unknown key 'durationn'")));
}

TEST(ScenarioErrors, UnknownNestedKeyNamesTheDottedKey) {
  const auto [path, msg] = loadError("unknown_nested.toml",
                                     "name = \"t\"\n"          // 1
                                     "[plant]\n"               // 2
                                     "robot = \"dehghani\"\n"  // 3
                                     "stepp = 0.02\n");        // 4
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("unknown key 'plant.stepp'")));

  const auto [path2, msg2] = loadError("unknown_nested2.toml",
                                       "[plant.step]\n"        // 1
                                       "x_start = 0.5\n"       // 2
                                       "heigth = 0.02\n");     // 3
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":"), HasSubstr("unknown key 'plant.step.heigth'")));
}

TEST(ScenarioErrors, WrongTypeNamesKeyAndUnit) {
  const auto [path, msg] = loadError("wrong_type.toml",
                                     "name = \"t\"\n"          // 1
                                     "[stop]\n"                // 2
                                     "duration = \"long\"\n"); // 3
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("'stop.duration'"),
                         HasSubstr("must be a number (s)")));

  const auto [path2, msg2] = loadError("wrong_type_int.toml",
                                       "[stop]\n"              // 1
                                       "max_steps = 2.5\n");   // 2
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":"), HasSubstr("'stop.max_steps'"),
                          HasSubstr("must be an integer in [0, 10000]")));

  const auto [path3, msg3] = loadError("wrong_type_array.toml",
                                       "[initial]\n"                 // 1
                                       "theta = [0.0, 0.1, 0.2]\n"); // 2
  EXPECT_THAT(msg3, AllOf(HasSubstr(path3 + ":"), HasSubstr("'initial.theta'"),
                          HasSubstr("array of 5 numbers (rad)")));
}

TEST(ScenarioErrors, OutOfRangeNamesTheAllowedRange) {
  const auto [path, msg] = loadError("range_duration.toml",
                                     "name = \"t\"\n"      // 1
                                     "[stop]\n"            // 2
                                     "duration = -1\n");   // 3
  // The lower bound is open: a zero-length run is meaningless.
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("'stop.duration' = -1"),
                         HasSubstr("outside (0, 600] s")));

  const auto [path2, msg2] = loadError("range_step.toml",
                                       "[plant]\n"           // 1
                                       "[plant.step]\n"      // 2
                                       "enabled = true\n"    // 3
                                       "height = 0.5\n");    // 4
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":"), HasSubstr("'plant.step.height' = 0.5"),
                          HasSubstr("outside [-0.1, 0.1] m")));

  const auto [path3, msg3] = loadError("range_scale.toml",
                                       "[plant.scale]\n"     // 1
                                       "torso_mass = 9.0\n"); // 2
  EXPECT_THAT(msg3, AllOf(HasSubstr(path3 + ":"), HasSubstr("'plant.scale.torso_mass' = 9"),
                          HasSubstr("outside [0.2, 5]")));

  const auto [path4, msg4] = loadError("range_theta.toml",
                                       "[initial]\n"                             // 1
                                       "theta = [0.0, 0.0, 0.0, 3.14, 12.0]\n"); // 2
  EXPECT_THAT(msg4, AllOf(HasSubstr(path4 + ":"), HasSubstr("'initial.theta'"),
                          HasSubstr("outside [-10, 10] rad")));
}

TEST(ScenarioErrors, BadEnumListsTheAllowedValues) {
  const auto [path, msg] = loadError("bad_enum.toml",
                                     "name = \"t\"\n"        // 1
                                     "[plant]\n"             // 2
                                     "contact = \"ice\"\n"); // 3
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("'plant.contact' = \"ice\""),
                         HasSubstr("rigid, soft, hunt_crossley")));
  const auto [path2, msg2] = loadError("bad_name.toml", "name = \"has space\"\n");
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":"), HasSubstr("'name'"), HasSubstr("[A-Za-z0-9_-]+")));
}

TEST(ScenarioErrors, TomlSyntaxErrorKeepsFileAndLine) {
  const auto [path, msg] = loadError("syntax.toml",
                                     "name = \"t\"\n"        // 1
                                     "[stop]\n"              // 2
                                     "duration = 1.0\n"      // 3
                                     "max_steps = = 3\n");   // 4
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":4:"), HasSubstr("TOML syntax error")));
}

TEST(ScenarioErrors, MissingFilesAreNamed) {
  const auto [path, msg] = loadError("missing_mjcf.toml",
                                     "[plant]\n"                         // 1
                                     "mjcf = \"no_such_plant.xml\"\n");  // 2
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("'plant.mjcf'"),
                         HasSubstr("no_such_plant.xml"), HasSubstr("does not exist")));

  const auto [path2, msg2] = loadError("missing_gait.toml",
                                       "[initial]\n"                      // 1
                                       "gait = \"gaits/no_gait.json\"\n"); // 2
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":"), HasSubstr("'initial.gait'"),
                          HasSubstr("no_gait.json"), HasSubstr("does not exist")));

  const std::string absent = (scratchRoot() / "absent.toml").string();
  EXPECT_THAT(scenarioErrorOf([&] { loadScenario(absent); }),
              AllOf(HasSubstr(absent), HasSubstr("does not exist")));
}

TEST(ScenarioErrors, FilesWithoutKeysNameTheFile) {
  for (const char* text : {"", " \n\t\n\n", "# a comment\n   # another\n"}) {
    const auto [path, msg] = loadError("no_keys.toml", text);
    EXPECT_THAT(msg, HasSubstr(path + ": no keys")) << "'" << text << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(ScenarioErrors, PathErrorsListEveryPlaceTried) {
  const auto [path, msg] = loadError("missing_mjcf_tried.toml",
                                     "[plant]\n"                       // 1
                                     "mjcf = \"no_such_plant.xml\"\n");  // 2
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":2: key 'plant.mjcf'"),
                         HasSubstr((scratchRoot() / "no_such_plant.xml").string()),  // beside the file
                         HasSubstr(sourcePath("no_such_plant.xml"))));               // the data root
  // The rule's second place: a path relative to the data root, from a file elsewhere.
  const Scenario s = loadScenario(writeScenarioFile("gait_from_root.toml",
                                                    "[initial]\ngait = \"models/gaits/dehghani_step035.json\"\n"));
  EXPECT_EQ(s.initial.gait, sourcePath("models/gaits/dehghani_step035.json"));
}

// ---- builder errors (Session construction inside runScenario) -------------

const char* kMuwuDspHead =
    "name = \"t\"\n"             // 1
    "[plant]\n"                  // 2
    "robot = \"muwu2004\"\n"     // 3
    "[controller]\n";            // 4

TEST(ScenarioErrors, UnknownControllerTypeListsTheTypes) {
  // Raised by the builder today; by parseScenario once it validates the type.
  const auto [path, msg] = anyStageError("bad_type.toml", std::string(kMuwuDspHead) +
                                                              "type = \"walkk\"\n");  // 5
  EXPECT_THAT(msg, AllOf(HasSubstr(path), HasSubstr("'controller.type' = \"walkk\""), HasSubstr("is not one of: ")));
  // Every built-in type is offered (a user's own registered type may be too).
  for (const char* type : {"dsp", "hzd", "law40", "passive", "pd_walk", "posture_ct"}) EXPECT_THAT(msg, HasSubstr(type));
}

TEST(ScenarioErrors, UnknownControllerOptionNamesTheDottedKey) {
  const auto [path, msg] = runError("bad_option.toml", std::string(kMuwuDspHead) +
                                                           "type = \"posture_ct\"\n"  // 5
                                                           "[controller.options]\n"   // 6
                                                           "kp = 100.0\n"             // 7
                                                           "kpp = 100.0\n");          // 8
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":"), HasSubstr("unknown key 'controller.options.kpp'")));

  const auto [path2, msg2] = runError("bad_option_kind.toml", std::string(kMuwuDspHead) +
                                                                  "type = \"dsp\"\n"        // 5
                                                                  "[controller.options]\n"  // 6
                                                                  "kind = \"pid\"\n");      // 7
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":"), HasSubstr("'controller.options.kind' = \"pid\""),
                          HasSubstr("is not one of"), HasSubstr("smc_tanh")));

  const auto [path3, msg3] = runError("bad_option_range.toml", std::string(kMuwuDspHead) +
                                                                   "type = \"posture_ct\"\n"  // 5
                                                                   "[controller.options]\n"   // 6
                                                                   "kd = -3.0\n");            // 7
  EXPECT_THAT(msg3, AllOf(HasSubstr(path3 + ":"), HasSubstr("'controller.options.kd' = -3"),
                          HasSubstr("outside [0, 10000] 1/s")));
}

TEST(ScenarioErrors, DurationLongerThanTheDspReference) {
  const auto [path, msg] = runError("long_dsp.toml", std::string(kMuwuDspHead) +
                                                         "type = \"dsp\"\n"         // 5
                                                         "[controller.options]\n"   // 6
                                                         "reference = \"step\"\n"   // 7
                                                         "[stop]\n"                 // 8
                                                         "duration = 0.2\n");       // 9
  // The 0.1 s walking DSP of seed 000 is the allowed maximum.
  EXPECT_THAT(msg, AllOf(HasSubstr(path), HasSubstr("'stop.duration' = 0.2"), HasSubstr("'step'"),
                         HasSubstr("0.1 s")));
}

TEST(ScenarioErrors, WalkingControllerNeedsAGait) {
  const auto [path, msg] = runError("law40_no_gait.toml", "[controller]\ntype = \"law40\"\n");
  EXPECT_THAT(msg, AllOf(HasSubstr(path), HasSubstr("initial.gait")));
}

// ---- FILE:LINE of the offending value -------------------------------------
// Every error names the line. Checked separately from the key and
// range above so that a lost line number shows up as its own failure:
// toml++ does not copy source regions when a table is copied, so a reader
// or a scenario that copies a table must carry the lines itself.

struct LineCase {
  const char* file;
  std::string text;
  int line;
};

TEST(ScenarioErrorLines, ParserErrorsNameTheLineOfTheValue) {
  const std::vector<LineCase> cases{
      {"l_unknown_top.toml", "name = \"t\"\ndurationn = 3.0\n", 2},
      {"l_unknown_nested.toml", "name = \"t\"\n[plant]\nrobot = \"dehghani\"\nstepp = 0.02\n", 4},
      {"l_wrong_type.toml", "name = \"t\"\n[stop]\nduration = \"long\"\n", 3},
      {"l_range.toml", "[plant]\n[plant.step]\nenabled = true\nheight = 0.5\n", 4},
      {"l_enum.toml", "name = \"t\"\n[plant]\ncontact = \"ice\"\n", 3},
      {"l_mjcf.toml", "[plant]\nmjcf = \"no_such_plant.xml\"\n", 2},
      {"l_gait.toml", "[initial]\ngait = \"gaits/no_gait.json\"\n", 2},
  };
  for (const LineCase& c : cases) {
    const auto [path, msg] = anyStageError(c.file, c.text);
    EXPECT_THAT(msg, HasSubstr(path + ":" + std::to_string(c.line) + ":")) << c.file;
  }
}

TEST(ScenarioErrorLines, ControllerErrorsNameTheLineOfTheValue) {
  const std::string head = kMuwuDspHead;  // lines 1-4
  const std::vector<LineCase> cases{
      {"l_ctrl_type.toml", head + "type = \"walkk\"\n", 5},
      {"l_ctrl_option.toml", head + "type = \"posture_ct\"\n[controller.options]\nkp = 100.0\nkpp = 1.0\n", 8},
      {"l_ctrl_kind.toml", head + "type = \"dsp\"\n[controller.options]\nkind = \"pid\"\n", 7},
      {"l_ctrl_range.toml", head + "type = \"posture_ct\"\n[controller.options]\nkd = -3.0\n", 7},
  };
  for (const LineCase& c : cases) {
    const auto [path, msg] = anyStageError(c.file, c.text);
    EXPECT_THAT(msg, HasSubstr(path + ":" + std::to_string(c.line) + ":")) << c.file;
  }
}

// ---- setKey and sweep-style overrides -------------------------------------

TEST(SetKey, CreatesSubTablesAndOverridesValues) {
  toml::table t;
  setKey(t, "a.b.c", toml::value<int64_t>(3));
  ASSERT_TRUE(t["a"].is_table());
  ASSERT_TRUE(t["a"]["b"].is_table());
  EXPECT_EQ(t["a"]["b"]["c"].value_exact<int64_t>(), 3);
  setKey(t, "a.b.c", toml::value<double>(0.25));  // override, with a new type
  EXPECT_EQ(t["a"]["b"]["c"].value_exact<double>(), 0.25);
  setKey(t, "a.d", toml::value<std::string>("x"));  // sibling in an existing table
  EXPECT_EQ(t["a"]["d"].value_exact<std::string>(), "x");
  EXPECT_TRUE(t["a"]["b"]["c"]);  // untouched
  setKey(t, "top", toml::value<bool>(true));
  EXPECT_EQ(t["top"].value_exact<bool>(), true);

  EXPECT_THAT(scenarioErrorOf([&] { setKey(t, "top.x", toml::value<int64_t>(1)); }),
              AllOf(HasSubstr("'top.x'"), HasSubstr("'top' is not a table")));
  EXPECT_THAT(scenarioErrorOf([&] { setKey(t, "a..b", toml::value<int64_t>(1)); }),
              HasSubstr("'a..b'"));
}

TEST(SetKey, OverridesAScenarioFileBeforeParsing) {
  const std::string base = sourcePath("scenarios/baseline_muwu_stand.toml");
  const Scenario ref = loadScenario(base);
  const Scenario s = loadWithOverrides(base, "stop.duration = 0.3\nplant.contact = \"soft\"\n"
                                             "controller.options.kind = \"equivalent\"\n"
                                             "plant.scale.torso_mass = 1.1\n");
  EXPECT_EQ(s.stop.duration, 0.3);
  EXPECT_EQ(s.stop.min_hip_height, ref.stop.min_hip_height);  // sibling kept (0.3 m in the file)
  EXPECT_EQ(s.plant.contact, "soft");
  EXPECT_EQ(s.plant.mjcf, "");  // the plant is generated from plant.robot for the contact family
  EXPECT_EQ(s.plant.robot, "muwu2004");
  EXPECT_EQ(s.controller.options["kind"].value_exact<std::string>(), "equivalent");
  EXPECT_EQ(s.controller.options["reference"].value_exact<std::string>(), "hold");  // kept
  EXPECT_EQ(s.plant.scale.torso.mass, 1.1);
  EXPECT_EQ(s.resolved["stop"]["duration"].value_exact<double>(), 0.3);
}

TEST(SetKey, OutOfRangeOverrideIsRejectedByParseScenario) {
  const std::string base = sourcePath("scenarios/baseline_muwu_stand.toml");
  EXPECT_THAT(scenarioErrorOf([&] { loadWithOverrides(base, "plant.scale.torso_mass = 7.0"); }),
              AllOf(HasSubstr(base), HasSubstr("'plant.scale.torso_mass' = 7"), HasSubstr("[0.2, 5]")));
  EXPECT_THAT(scenarioErrorOf([&] { loadWithOverrides(base, "stop.duration = 900.0"); }),
              AllOf(HasSubstr("'stop.duration' = 900"), HasSubstr("(0, 600] s")));
  EXPECT_THAT(scenarioErrorOf([&] { loadWithOverrides(base, "plant.friction = \"high\""); }),
              AllOf(HasSubstr("'plant.friction'"), HasSubstr("must be a number")));
  EXPECT_THAT(scenarioErrorOf([&] { loadWithOverrides(base, "plant.frction = 0.5"); }),
              HasSubstr("unknown key 'plant.frction'"));
}

}  // namespace
}  // namespace fivelink::harness::test

namespace fivelink::harness::test {
namespace {

// [plant.hunt_crossley] (seed 002 Table 3 constants): only on that ground,
// within range, and the LuGre beta given once.
TEST(ScenarioErrors, HuntCrossleyKeys) {
  const auto [path, msg] = loadError("hc_on_rigid.toml",
                                     "[plant]\n"                  // 1
                                     "contact = \"rigid\"\n"      // 2
                                     "[plant.hunt_crossley]\n"    // 3
                                     "delta_v = 1e6\n");          // 4
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":4:"), HasSubstr("'plant.hunt_crossley.delta_v'"),
                         HasSubstr("needs plant.contact = \"hunt_crossley\"")));
  const auto [path2, msg2] = loadError("hc_range.toml",
                                       "[plant]\n"                     // 1
                                       "contact = \"hunt_crossley\"\n" // 2
                                       "[plant.hunt_crossley]\n"       // 3
                                       "n = 4\n");                     // 4
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":4:"), HasSubstr("'plant.hunt_crossley.n' = 4"),
                          HasSubstr("outside [1, 3]")));
  const auto [path3, msg3] = loadError("hc_beta_twice.toml",
                                       "[plant]\n"                     // 1
                                       "contact = \"hunt_crossley\"\n" // 2
                                       "friction = 0.4\n"              // 3
                                       "[plant.hunt_crossley]\n"       // 4
                                       "beta = 0.5\n");                // 5
  EXPECT_THAT(msg3, AllOf(HasSubstr(path3 + ":5:"), HasSubstr("give the LuGre beta once")));
  // plant.friction is beta on this ground; the other constants keep Table 3.
  const Scenario s = loadScenario(writeScenarioFile("hc_friction.toml",
                                                    "[plant]\ncontact = \"hunt_crossley\"\nfriction = 0.3\n"));
  EXPECT_DOUBLE_EQ(s.plant.hunt_crossley.beta, 0.3);
  EXPECT_DOUBLE_EQ(s.plant.hunt_crossley.k_v, 8.9e5);
  // Its resolved table keeps both (friction also sets MuJoCo's μ of the link
  // geoms) and parses back to the same scenario.
  const Scenario again = parseScenario(s.resolved, "resolved_hc");
  ASSERT_TRUE(again.plant.friction.has_value());
  EXPECT_DOUBLE_EQ(*again.plant.friction, 0.3);
  EXPECT_DOUBLE_EQ(again.plant.hunt_crossley.beta, 0.3);
}

}  // namespace
}  // namespace fivelink::harness::test
