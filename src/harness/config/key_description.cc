#include "harness/config/key_description.h"

#include "controllers/controller_registry.h"
#include "harness/config/disturbance_spec.h"
#include "harness/config/scenario_keys.h"

namespace fivelink::harness {
namespace {

const char* kOptionsPrefix = "controller.options.";

/// The kind of the [[disturbance]] entry named `name` (name defaults to kind).
std::string disturbanceKindNamed(const toml::table& base, const std::string& name) {
  const toml::array* arr = base["disturbance"].as_array();
  if (!arr) return "";
  for (const auto& e : *arr) {
    const toml::table* t = e.as_table();
    if (!t) continue;
    const auto n = (*t)["name"].value<std::string>();
    const auto k = (*t)["kind"].value<std::string>();
    if ((n && *n == name) || (!n && k && *k == name)) return k.value_or("");
  }
  return "";
}

}  // namespace

KeyDescription describeKey(const toml::table& base, const std::string& dotted) {
  if (isDisturbanceKey(dotted)) {
    const size_t a = dotted.find('.'), b = dotted.find('.', a + 1);
    if (b != std::string::npos) {
      const std::string kind = disturbanceKindNamed(base, dotted.substr(a + 1, b - a - 1));
      if (const DisturbanceKind* k = findDisturbanceKind(kind)) {
        for (const DisturbanceKey& key : k->keys) {
          if (key.key == dotted.substr(b + 1)) return {kind + ": " + key.meaning, key.unit};
        }
      }
    }
    return {dotted, ""};
  }
  if (dotted.rfind(kOptionsPrefix, 0) == 0) {
    const std::string leaf = dotted.substr(std::string(kOptionsPrefix).size());
    const auto type = base["controller"]["type"].value<std::string>();
    if (const controllers::ControllerType* c = type ? controllers::findControllerType(*type) : nullptr) {
      for (const controllers::OptionKey& o : c->options) {
        if (o.key == leaf) return {*type + ": " + o.meaning, o.unit};
      }
    }
    return {dotted, ""};
  }
  if (const ScenarioKey* k = findScenarioKey(dotted); k && k->type != KeyType::kTable) {
    // The table's meanings are written under their section's heading: name it.
    const size_t leaf = dotted.rfind('.');
    const size_t from = leaf == std::string::npos ? std::string::npos : dotted.rfind('.', leaf - 1);
    const std::string section = leaf == std::string::npos ? "" : dotted.substr(from == std::string::npos ? 0 : from + 1,
                                                                             leaf - (from == std::string::npos ? 0 : from + 1));
    return {section.empty() ? k->meaning : section + ": " + k->meaning, k->unit};
  }
  return {dotted, ""};
}

}  // namespace fivelink::harness
