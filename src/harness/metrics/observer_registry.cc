#include "harness/metrics/observer_registry.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::harness {
namespace {

std::map<std::string, ObserverType>& registry() {
  static std::map<std::string, ObserverType> r;  // built on first use: safe from static initialisers
  return r;
}

std::set<std::string>& reservedNames() {
  static std::set<std::string> r;  // built on first use, as registry()
  return r;
}

std::logic_error clash(const ObserverType& type) {
  return std::logic_error(fmt::format(
      "{}: observer '{}' has the name of a key the harness writes in metrics (metrics.{}); choose another name",
      type.source_file, type.name, type.name));
}

}  // namespace

const std::map<std::string, ObserverType>& observerRegistry() { return registry(); }

std::vector<const ObserverType*> observerTypesInOrder() {
  std::vector<const ObserverType*> out;
  for (const bool builtin : {true, false})
    for (const auto& [name, type] : registry())  // a std::map: by name
      if (type.builtin == builtin) out.push_back(&type);
  return out;
}

std::vector<std::string> builtinObserverNames() {
  std::vector<std::string> names;
  for (const auto& [name, type] : registry())
    if (type.builtin) names.push_back(name);
  return names;
}

bool registerObserver(ObserverType type) {
  const std::string name = type.name;
  const std::string file = type.source_file;
  if (name.empty() || name.find_first_of(".[] ") != std::string::npos)
    throw std::logic_error(fmt::format("{}: observer name '{}' must be a non-empty key without '.', '[', ']' or ' '",
                                       file, name));
  if ((type.samples & (kControlSamples | kStepSamples | kTouchdownEvents)) == 0)
    throw std::logic_error(fmt::format("{}: observer '{}' subscribes to no samples", file, name));
  if (type.keys.empty())
    throw std::logic_error(fmt::format("{}: observer '{}' declares no schema entry", file, name));
  if (!type.make) throw std::logic_error(fmt::format("{}: observer '{}' has no factory", file, name));
  if (reservedNames().count(name)) throw clash(type);
  if (!registry().emplace(name, std::move(type)).second)
    throw std::logic_error(fmt::format("{}: observer '{}' registered twice", file, name));
  return true;
}

bool reserveMetricsNames(const std::vector<std::string>& names) {
  for (const std::string& name : names)
    if (const auto it = registry().find(name); it != registry().end()) throw clash(it->second);
  reservedNames().insert(names.begin(), names.end());
  return true;
}

std::string observerSummaryKey(const ObserverType& type, const ObserverKey& key) {
  return key.key.empty() ? "metrics." + type.name : "metrics." + type.name + "." + key.key;
}

}  // namespace fivelink::harness
