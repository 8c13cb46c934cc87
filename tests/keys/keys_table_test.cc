// The key table drives parsing and scenario.resolved.toml: every key with a
// fixed default is written with it, every range is enforced, and every key of
// the table is documented.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "harness/config/scenario_keys.h"

namespace fivelink::harness {
namespace {

using ::testing::HasSubstr;

/// A table holding `value` at the dotted key.
toml::table withKey(const std::string& dotted, const toml::node& value) {
  toml::table t;
  setKey(t, dotted, value);
  return t;
}

std::string errorOf(const toml::table& t) {
  try {
    parseScenario(t, "k.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioKeyTable, KeysAreUniqueAndDocumented) {
  std::set<std::string> seen;
  for (const ScenarioKey& k : scenarioKeys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_TRUE(k.store && k.resolved) << k.key;
    EXPECT_EQ(findScenarioKey(k.key), &k);
  }
  EXPECT_EQ(findScenarioKey("controller.options.kp")->key, "controller.options");
  EXPECT_EQ(findScenarioKey("plant.nope"), nullptr);
}

TEST(ScenarioKeyTable, ResolvedWritesEveryFixedDefault) {
  const Scenario s = parseScenario(toml::table{{"description", "defaults"}}, "defaults.toml");
  for (const ScenarioKey& k : scenarioKeys()) {
    if (std::holds_alternative<std::monostate>(k.fallback) || k.key.find("hunt_crossley") != std::string::npos)
      continue;
    if (k.key == "record.compare_with") continue;  // "" (none) is not written
    // written only when the file sets them (a controller starting on its gait refuses them)
    if (k.key == "initial.theta" || k.key == "initial.dtheta") continue;
    const bool is_all_factor = k.key.rfind("plant.scale.", 0) == 0 || k.key.rfind("controller.mismatch.", 0) == 0;
    if (is_all_factor && k.key.find('_') == std::string::npos) continue;  // folded into <link>_<field>
    const toml::node* n = s.resolved.at_path(k.key).node();
    ASSERT_NE(n, nullptr) << k.key << " is missing from the resolved table";
    if (const double* d = std::get_if<double>(&k.fallback)) {
      EXPECT_EQ(n->value<double>(), *d) << k.key;
    }
    if (const bool* b = std::get_if<bool>(&k.fallback)) {
      EXPECT_EQ(n->value<bool>(), *b) << k.key;
    }
  }
  // And the resolved table parses back to itself.
  const Scenario again = parseScenario(s.resolved, "defaults.toml");
  std::ostringstream a, b;
  a << s.resolved;
  b << again.resolved;
  EXPECT_EQ(a.str(), b.str());
}

TEST(ScenarioKeyTable, EveryNumberRangeIsEnforcedWithTheKeyAndRange) {
  for (const ScenarioKey& k : scenarioKeys()) {
    if (k.type != KeyType::kNumber && k.type != KeyType::kInteger) continue;
    toml::table t = withKey(k.key, toml::value<double>(k.hi + 1.0 + std::abs(k.hi)));
    if (k.key.rfind("plant.hunt_crossley.", 0) == 0) setKey(t, "plant.contact", toml::value<std::string>("hunt_crossley"));
    const std::string msg = errorOf(t);
    EXPECT_THAT(msg, HasSubstr("key '" + k.key + "'")) << k.key;
    if (k.type == KeyType::kNumber) {
      EXPECT_THAT(msg, HasSubstr(fmt::format("{}, {}]", k.lo, k.hi))) << k.key;
    }
  }
}

}  // namespace
}  // namespace fivelink::harness
