#include "harness/config/scenario.h"

#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "harness/config/scenario_keys.h"
#include "harness/config/toml_reader.h"

namespace fivelink::harness {
namespace fs = std::filesystem;
namespace {

/// Defaults and checks that involve more than one key.
void applyCrossKeyRules(Scenario& s, const std::map<std::string, std::string>& given) {
  StepSpec& step = s.plant.step;
  if (!given.count("plant.step.enabled")) step.enabled = given.count("plant.step.height") > 0;
  if (step.enabled && step.height == 0.0) step.enabled = false;

  engine::HuntCrossleyParams& h = s.plant.hunt_crossley;
  const bool beta_given = given.count("plant.hunt_crossley.beta") > 0;
  if (s.plant.contact != "hunt_crossley") {
    for (const auto& [key, where] : given)
      if (key.rfind("plant.hunt_crossley.", 0) == 0)
        throw ScenarioError(fmt::format("{} needs plant.contact = \"hunt_crossley\" (is \"{}\")", where,
                                        s.plant.contact));
    h = engine::HuntCrossleyParams{};
    return;
  }
  if (!beta_given) {
    if (s.plant.friction) h.beta = *s.plant.friction;
  } else if (s.plant.friction && h.beta != *s.plant.friction) {
    throw ScenarioError(fmt::format("{}: give the LuGre beta once, as plant.friction or as "
                                    "plant.hunt_crossley.beta (here {} and {})",
                                    given.at("plant.hunt_crossley.beta"), *s.plant.friction, h.beta));
  }
}

}  // namespace

Scenario parseScenario(const toml::table& table, const std::string& source) {
  Scenario s;
  s.source = source;
  s.controller.source = source;
  applyCrossKeyRules(s, readScenarioKeys(table, source, s));
  s.resolved = resolvedScenarioTable(s);
  return s;
}

toml::table readToml(const std::string& path) { return readTomlFile(path); }

Scenario loadScenario(const std::string& path) { return parseScenario(readToml(path), path); }

void setKey(toml::table& table, const std::string& dotted, const toml::node& value) {
  if (isDisturbanceKey(dotted)) {
    setDisturbanceKey(table, dotted, value);
    return;
  }
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw ScenarioError(fmt::format("bad dotted key '{}'", dotted));
    parts.push_back(part);
  }
  if (parts.empty()) throw ScenarioError("empty key");
  toml::table* t = &table;
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    toml::node* n = t->get(parts[k]);
    if (!n) {
      t->insert(parts[k], toml::table{});
      n = t->get(parts[k]);
    }
    t = n->as_table();
    if (!t) throw ScenarioError(fmt::format("key '{}': '{}' is not a table", dotted, parts[k]));
  }
  value.visit([&](const auto& v) { t->insert_or_assign(parts.back(), v); });
}

}  // namespace fivelink::harness
