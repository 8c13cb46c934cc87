// [[disturbance]] keys: one-line errors naming the file, the key and the
// range; the resolved scenario round trip; sweeps over
// disturbance.<name>.<key>.
#include <gtest/gtest.h>

#include "config/toml_reader.h"
#include "disturbance_fixture.h"
#include "harness/sweep/sweep_spec.h"

namespace fivelink::harness::test {
namespace {

std::string errorOf(const std::string& entries) {
  return scenarioErrorOf([&] { nominalWith(entries); });
}

TEST(DisturbanceKeysTest, BadEntriesNameTheFileTheKeyAndTheRange) {
  std::string e = errorOf("[[disturbance]]\nkind = \"wind\"\n");
  EXPECT_NE(e.find("disturbance[0].kind"), std::string::npos) << e;
  EXPECT_NE(e.find("push"), std::string::npos) << e;  // lists the kinds
  EXPECT_NE(e.find(".toml:"), std::string::npos) << e;
  e = errorOf("[[disturbance]]\nkind = \"push\"\nmagnitud = 3.0\n");
  EXPECT_NE(e.find("disturbance[0].magnitud"), std::string::npos) << e;
  EXPECT_NE(e.find("magnitude"), std::string::npos) << e;  // lists the allowed keys
  e = errorOf("[[disturbance]]\nkind = \"push\"\nmagnitude = -3.0\n");
  EXPECT_NE(e.find("disturbance[0].magnitude"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 10000] N"), std::string::npos) << e;
  e = errorOf("[[disturbance]]\nkind = \"sensor_delay\"\nperiods = 1.5\n");
  EXPECT_NE(e.find("disturbance[0].periods"), std::string::npos) << e;
  e = errorOf("[[disturbance]]\nkind = \"push\"\nstart = 1.0\nafter_touchdown = 2\n");
  EXPECT_NE(e.find("either 'start' or 'after_touchdown'"), std::string::npos) << e;
  e = errorOf("[[disturbance]]\nkind = \"push\"\n[[disturbance]]\nkind = \"push\"\n");
  EXPECT_NE(e.find("unique 'name'"), std::string::npos) << e;
  e = errorOf("[[disturbance]]\nkind = \"stairs\"\npositions = [0.5, 0.4]\nheights = [0.01, 0.02]\n");
  EXPECT_NE(e.find("must increase"), std::string::npos) << e;
  e = errorOf("[[disturbance]]\nkind = \"torque_limit\"\n");
  EXPECT_NE(e.find("needs 'limit'"), std::string::npos) << e;
  for (const std::string& m : {e}) EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
}

TEST(DisturbanceKeysTest, ResolvedScenarioListsEveryValueAndReadsBack) {
  const Scenario s = nominalWith("[[disturbance]]\nkind = \"push\"\nname = \"shove\"\nafter_touchdown = 2\n"
                                 "[[disturbance]]\nkind = \"sensor_noise\"\n");
  ASSERT_EQ(s.disturbances.size(), 2u);
  const toml::array* arr = s.resolved["disturbance"].as_array();
  ASSERT_NE(arr, nullptr);
  const toml::table& push = *arr->get(0)->as_table();
  EXPECT_EQ(push["name"].value<std::string>(), "shove");
  EXPECT_EQ(push["delay"].value<double>(), 0.0);      // the default after a touchdown
  EXPECT_FALSE(push.contains("start"));               // not with after_touchdown
  EXPECT_EQ(push["magnitude"].value<double>(), 50.0);
  const Scenario again = parseScenario(s.resolved, "resolved.toml");
  ASSERT_EQ(again.disturbances.size(), 2u);
  EXPECT_EQ(again.disturbances[0].values, s.disturbances[0].values);
  EXPECT_EQ(again.disturbances[1].values, s.disturbances[1].values);
}

TEST(DisturbanceKeysTest, SweepAxesAddressDisturbanceKeysByName) {
  const std::string base = writeScenarioFile(
      "sweep_base.toml",
      "name = \"b\"\n[[disturbance]]\nkind = \"push\"\nname = \"shove\"\n[[disturbance]]\nkind = \"sensor_delay\"\n"
      "[controller]\ntype = \"passive\"\n");
  auto sweep = [&](const std::string& body) {
    return parseSweep(config::parseTomlText("base = \"" + base + "\"\nseed = 1\n" + body, "sweep.toml"), "sweep.toml");
  };
  const SweepSpec spec = sweep("[set]\ndisturbance.sensor_delay.periods = 3\n"
                               "[[axis]]\nkey = \"disturbance.shove.magnitude\"\nvalues = [10.0, 80.0]\n");
  const Scenario run = parseScenario(runTable(spec, expandRun(spec, 1)), "run");
  EXPECT_EQ(run.disturbances.at(0).number("magnitude"), 80.0);
  EXPECT_EQ(run.disturbances.at(1).integer("periods"), 3);
  std::string e;
  try {
    sweep("[[axis]]\nkey = \"disturbance.nobody.magnitude\"\nvalues = [1.0]\n");
  } catch (const ScenarioError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("no [[disturbance]] named 'nobody'"), std::string::npos) << e;
  e.clear();
  try {
    sweep("[[axis]]\nkey = \"disturbance.shove.periods\"\nvalues = [1]\n");
  } catch (const ScenarioError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("no key 'periods'"), std::string::npos) << e;
  e.clear();
  try {
    sweep("[set]\ndisturbance.shove.magnitude = -1.0\n");
  } catch (const ScenarioError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("[0, 10000] N"), std::string::npos) << e;
}

}  // namespace
}  // namespace fivelink::harness::test
