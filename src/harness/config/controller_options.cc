#include "harness/config/controller_options.h"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "harness/config/toml_reader.h"
#include "model/robot_file.h"

namespace fivelink::harness {

using controllers::OptionKey;
using controllers::OptionType;
using controllers::OptionValue;

const controllers::ControllerType& scenarioControllerType(const Scenario& s) {
  const controllers::ControllerType* t = controllers::findControllerType(s.controller.type);
  if (!t)
    throw ScenarioError(fmt::format("{} = \"{}\" is not one of: {}", s.controller.type_where, s.controller.type,
                                    fmt::join(controllerTypes(), ", ")));
  return *t;
}

namespace {

/// Reads one declared key with the strict reader (its messages name
/// FILE:LINE, the dotted key and the allowed range).
OptionValue readOption(const OptionKey& k, TomlReader& r) {
  const bool given = r.has(k.key);
  if (!given && std::holds_alternative<std::monostate>(k.fallback)) {
    r.take(k.key);
    return std::monostate{};
  }
  switch (k.type) {
    case OptionType::kNumber:
      return r.number(k.key, given ? 0.0 : std::get<double>(k.fallback), k.lo, k.hi, k.unit, k.lo_open);
    case OptionType::kInteger:
      return r.integer64(k.key, given ? 0 : std::get<int64_t>(k.fallback), static_cast<int64_t>(k.lo),
                         static_cast<int64_t>(k.hi));
    case OptionType::kBool:
      return r.boolean(k.key, given ? false : std::get<bool>(k.fallback));
    case OptionType::kString:
      return r.string(k.key, given ? std::string() : std::get<std::string>(k.fallback), k.allowed);
    case OptionType::kNumberList:
      return r.numbers(k.key, given ? std::vector<double>() : std::get<std::vector<double>>(k.fallback), k.count,
                       k.lo, k.hi, k.unit);
  }
  return std::monostate{};
}

}  // namespace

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
    OptionValue v = readOption(k, reader);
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
  for (const auto& entry : o.values()) {
    const std::string& key = entry.first;  // not a structured binding: clang 14 cannot capture one
    const auto& v = entry.second;
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::monostate>) {
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            toml::array a;
            for (double d : x) a.push_back(d);
            t.insert(key, std::move(a));
          } else {
            t.insert(key, x);
          }
        },
        v);
  }
  return t;
}

}  // namespace fivelink::harness
