#include "harness/config/scenario.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "harness/config/scenario_keys.h"
#include "harness/config/toml_reader.h"

namespace fivelink::harness {
namespace fs = std::filesystem;
namespace {

/// The terrain entry [plant.step] spells (disturbance kind "step"): first in
/// the list, so its box is the plant's first and its edge the first riser.
DisturbanceSpec plantStepEntry(const Scenario& s, const std::map<std::string, std::string>& given) {
  DisturbanceSpec d;
  d.kind = "step";
  d.name = kPlantStepEntry;
  d.where = fmt::format("{}: key 'plant.step'", s.source);
  d.values = {{"x_start", s.plant.step.x_start}, {"height", s.plant.step.height}, {"length", s.plant.step.length}};
  for (const char* k : {"x_start", "height", "length"}) {
    const auto it = given.find(std::string("plant.step.") + k);
    if (it == given.end()) continue;
    d.given.insert(k);
    d.key_where[k] = it->second;
  }
  return d;
}

/// Defaults and checks that involve more than one key.
void applyCrossKeyRules(Scenario& s, const std::map<std::string, std::string>& given) {
  StepSpec& step = s.plant.step;
  if (!given.count("plant.step.enabled")) step.enabled = given.count("plant.step.height") > 0;
  if (step.enabled && step.height == 0.0) step.enabled = false;
  if (step.enabled) s.disturbances.insert(s.disturbances.begin(), plantStepEntry(s, given));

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
  for (size_t from = 0; from < dotted.size();) {
    const size_t dot = std::min(dotted.find('.', from), dotted.size());
    if (dot == from) throw ScenarioError(fmt::format("bad dotted key '{}'", dotted));
    parts.push_back(dotted.substr(from, dot - from));
    from = dot + 1;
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
