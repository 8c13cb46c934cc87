#include "harness/config/controller_options.h"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "config/key_spec.h"
#include "harness/config/toml_reader.h"
#include "model/robot_file.h"

namespace fivelink::harness {

using controllers::OptionKey;
using controllers::OptionValue;

const controllers::ControllerType& scenarioControllerType(const Scenario& s) {
  const controllers::ControllerType* t = controllers::findControllerType(s.controller.type);
  if (!t)
    throw ScenarioError(fmt::format("{} = \"{}\" is not one of: {}", s.controller.type_where, s.controller.type,
                                    fmt::join(controllerTypes(), ", ")));
  return *t;
}

std::vector<std::string> controllerTypes() {
  std::vector<std::string> out;
  for (const auto& [k, v] : controllers::controllerRegistry()) out.push_back(k);
  return out;
}

bool robotHasActuatedAnkles(const std::string& robot) { return model::loadRobot(robot).anklesActuated(); }

controllers::Options resolveControllerOptions(const Scenario& s) {
  const controllers::ControllerType& type = scenarioControllerType(s);
  TomlReader reader(s.controller.options, s.source, "controller.options.", s.controller.option_lines);
  std::vector<std::string> names;
  for (const OptionKey& k : type.options) names.push_back(k.key);
  if (names.empty()) {
    reader.finish();  // "unknown key" for any key: this type declares none
  } else {
    reader.only(names);
  }
  controllers::Options out;
  for (const OptionKey& k : type.options) {
    const bool given = reader.has(k.key);
    OptionValue v = config::readKeyValue(k, reader);
    out.set(k.key, std::move(v), given, reader.where(k.key));
  }
  reader.finish();
  return out;
}

toml::table resolvedControllerOptions(const Scenario& s) {
  if (!controllers::findControllerType(s.controller.type)) return s.controller.options;
  controllers::Options o;
  try {
    o = resolveControllerOptions(s);
  } catch (const ScenarioError&) {
    return s.controller.options;  // not checked yet: buildController reports it
  }
  toml::table t;
  for (const auto& [key, v] : o.values()) config::insertKeyValue(t, key, v);
  return t;
}

}  // namespace fivelink::harness
