// The controller registry: every built-in type registers itself (also when
// linked statically) and a user's own type may join them, declared options are checked with FILE:LINE, the key
// and the range, written into scenario.resolved.toml with their resolved
// values, and documented per type in docs/scenarios.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "controllers/controller_registry.h"
#include "harness/config/controller_options.h"
#include "harness/config/scenario_keys.h"
#include "harness/harness_fixture.h"

namespace fivelink::harness::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr const char* kHead =
    "name = \"t\"\n"             // 1
    "[plant]\n"                  // 2
    "robot = \"dehghani\"\n"     // 3
    "[controller]\n";            // 4

// The built-ins are known by name; a type of a user's own file may be
// registered beside them (the extra-type build of tests/plugin/CMakeLists.txt
// adds one) and is neither forbidden nor counted as built-in.
TEST(ControllerRegistry, EveryBuiltInTypeRegistersItself) {
  EXPECT_THAT(controllers::builtinControllerTypes(),
              ::testing::ElementsAre("dsp", "hzd", "law40", "passive", "pd_walk", "posture_ct"));
  for (const std::string& name : controllers::builtinControllerTypes())
    EXPECT_THAT(controllerTypes(), ::testing::Contains(name));
  const controllers::ControllerType* t = controllers::findControllerType("law40");
  ASSERT_NE(t, nullptr);
  std::vector<std::string> keys;
  for (const auto& k : t->options) keys.push_back(k.key);
  EXPECT_THAT(keys, ::testing::ElementsAre("kv", "kp", "arm_s", "late_touchdown", "analytic_steps"));
}

TEST(ControllerRegistry, UnknownOptionListsTheDeclaredKeys) {
  const std::string path = writeScenarioFile("pd_unknown.toml", std::string(kHead) +
                                                                    "type = \"pd_walk\"\n"     // 5
                                                                    "[controller.options]\n"   // 6
                                                                    "kpp = 1.0\n");            // 7
  const Scenario s = loadScenario(path);
  const std::string msg = scenarioErrorOf([&] { resolveControllerOptions(s); });
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":7"), HasSubstr("unknown key 'controller.options.kpp'"),
                         HasSubstr("allowed: kp, kd")));
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(ControllerRegistry, RangeAndTypeErrorsNameFileLineKeyAndRange) {
  const std::string path = writeScenarioFile("pd_range.toml", std::string(kHead) +
                                                                  "type = \"pd_walk\"\n"    // 5
                                                                  "[controller.options]\n"  // 6
                                                                  "kd = -1.0\n");           // 7
  const std::string msg = scenarioErrorOf([&] { resolveControllerOptions(loadScenario(path)); });
  EXPECT_THAT(msg, AllOf(HasSubstr(path + ":7"), HasSubstr("'controller.options.kd' = -1"),
                         HasSubstr("outside [0, 10000] N·m·s/rad")));

  const std::string path2 = writeScenarioFile("pd_type.toml", std::string(kHead) +
                                                                  "type = \"pd_walk\"\n"        // 5
                                                                  "[controller.options]\n"      // 6
                                                                  "phase = \"hip\"\n");         // 7
  const std::string msg2 = scenarioErrorOf([&] { resolveControllerOptions(loadScenario(path2)); });
  EXPECT_THAT(msg2, AllOf(HasSubstr(path2 + ":7"), HasSubstr("'controller.options.phase' = \"hip\""),
                          HasSubstr("time, stance_shank")));
}

TEST(ControllerRegistry, ResolvedFileListsEveryDeclaredOption) {
  const std::string path = writeScenarioFile("law_resolved.toml", std::string(kHead) +
                                                                      "type = \"law40\"\n"      // 5
                                                                      "[controller.options]\n"  // 6
                                                                      "kp = 300\n");            // 7
  const Scenario s = loadScenario(path);
  const toml::table t = resolvedScenarioTable(s);
  const toml::table* o = t["controller"]["options"].as_table();
  ASSERT_NE(o, nullptr);
  EXPECT_DOUBLE_EQ((*o)["kp"].value<double>().value_or(-1), 300.0);
  EXPECT_DOUBLE_EQ((*o)["kv"].value<double>().value_or(-1), 37.5);
  EXPECT_EQ((*o)["late_touchdown"].value<std::string>().value_or(""), "quadratic");
  EXPECT_EQ((*o)["analytic_steps"].value<int64_t>().value_or(-1), 0);
}

TEST(ControllerRegistry, DocsListEveryBuiltInTypeAndItsOptionsAndNoOther) {
  const std::string md = scenarioKeysMarkdown();
  for (const auto& [name, type] : controllers::controllerRegistry()) {
    if (!type.builtin) {
      EXPECT_THAT(md, ::testing::Not(HasSubstr("`controller.type = \"" + name + "\"`")));
      EXPECT_THAT(md, ::testing::Not(HasSubstr(type.summary)));
      continue;
    }
    EXPECT_THAT(md, HasSubstr("`controller.type = \"" + name + "\"`"));
    for (const auto& k : type.options) EXPECT_THAT(md, HasSubstr("| `" + k.key + "` |")) << name;
  }
}

}  // namespace
}  // namespace fivelink::harness::test
