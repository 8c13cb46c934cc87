// docs/scenarios.md: the key tables generated from scenarioKeys(), between
// the hand-written parts of harness/scenario_docs_text.h.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "controllers/controller_registry.h"
#include "harness/config/disturbance_spec.h"
#include "harness/config/scenario_docs_text.h"
#include "harness/config/scenario_keys.h"

namespace fivelink::harness {
namespace {

struct Section {
  const char* prefix;  ///< "" = top level
  const char* title;
};

const Section kSections[] = {
    {"", "## Top level"},
    {"plant.", "## `[plant]`: the MuJoCo plant (unknown to the controller)"},
    {"controller.", "## `[controller]`"},
    {"initial.", "## `[initial]`"},
    {"stop.", "## `[stop]`"},
    {"record.", "## `[record]`"},
};

std::string sectionOf(const std::string& key) {
  for (const char* s : {"plant.", "controller.", "initial.", "stop.", "record."})
    if (key.rfind(s, 0) == 0) return s;
  return "";
}

std::string rangeText(const ScenarioKey& k) {
  const std::string unit = k.unit.empty() ? "" : " " + k.unit;
  switch (k.type) {
    case KeyType::kNumber:
      return fmt::format("{}{}, {}]{}", k.lo_open ? "(" : "[", k.lo, k.hi, unit);
    case KeyType::kInteger:
      return fmt::format("[{}, {}]", static_cast<int64_t>(k.lo), static_cast<int64_t>(k.hi));
    case KeyType::kBool:
      return "true, false";
    case KeyType::kString:
      return k.allowed.empty() ? "text" : fmt::format("{}", fmt::join(k.allowed, ", "));
    case KeyType::kNumberList:
      return fmt::format("{} numbers in [{}, {}]{}", k.count, k.lo, k.hi, unit);
    case KeyType::kPath:
      return "a file (path rule)";
    case KeyType::kTable:
      return "table";
  }
  return "";
}

std::string defaultText(const ScenarioKey& k) {
  if (!k.default_doc.empty()) return k.default_doc;
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) return v.empty() ? "\"\"" : v;
        else if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int64_t>) return fmt::format("{}", v);
        else return "";
      },
      k.fallback);
}

/// A declared controller option as a key-table row (same columns).
ScenarioKey asScenarioKey(const controllers::OptionKey& o) {
  ScenarioKey k;
  k.key = o.key;
  k.unit = o.unit;
  k.lo = o.lo;
  k.hi = o.hi;
  k.lo_open = o.lo_open;
  k.count = o.count;
  k.allowed = o.allowed;
  k.default_doc = o.default_doc;
  k.meaning = o.meaning;
  switch (o.type) {
    case controllers::OptionType::kNumber: k.type = KeyType::kNumber; break;
    case controllers::OptionType::kInteger: k.type = KeyType::kInteger; break;
    case controllers::OptionType::kBool: k.type = KeyType::kBool; break;
    case controllers::OptionType::kString: k.type = KeyType::kString; break;
    case controllers::OptionType::kNumberList: k.type = KeyType::kNumberList; break;
  }
  std::visit([&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (!std::is_same_v<T, std::monostate>) k.fallback = v;
  }, o.fallback);
  if (o.type == controllers::OptionType::kNumberList && k.default_doc.empty())
    if (const auto* v = std::get_if<std::vector<double>>(&o.fallback))
      k.default_doc = fmt::format("[{}]", fmt::join(*v, ", "));
  return k;
}

/// The range column of a key row; `controller.type` lists the built-in types
/// of the registry (a user's own registered type is allowed too).
std::string rangeColumn(const ScenarioKey& k) {
  if (k.key != "controller.type") return rangeText(k);
  return fmt::format("{}, or a type of your own", fmt::join(controllers::builtinControllerTypes(), ", "));
}

/// One table of [controller.options] per built-in controller type (a user's
/// own registered type does not change the page).
std::string controllerOptionsMarkdown() {
  std::ostringstream md;
  for (const auto& [name, type] : controllers::controllerRegistry()) {
    if (!type.builtin) continue;
    md << fmt::format("\n### `controller.type = \"{}\"`\n\n{}.\n\n", name, type.summary);
    if (type.options.empty()) {
      md << "No options.\n";
      continue;
    }
    md << "| key | default | range / values | meaning |\n| --- | --- | --- | --- |\n";
    for (const controllers::OptionKey& o : type.options) {
      const ScenarioKey k = asScenarioKey(o);
      md << fmt::format("| `{}` | {} | {} | {} |\n", k.key, defaultText(k), rangeText(k), k.meaning);
    }
  }
  return md.str();
}

}  // namespace

std::string scenarioKeysMarkdown() {
  std::ostringstream md;
  md << docs_text::kIntro;
  for (const Section& section : kSections) {
    md << "\n" << section.title << "\n\n";
    md << "| key | default | range / values | meaning |\n| --- | --- | --- | --- |\n";
    for (const ScenarioKey& k : scenarioKeys()) {
      if (sectionOf(k.key) != section.prefix || k.doc_key == "-") continue;
      const std::string label =
          k.doc_key.empty() ? fmt::format("`{}`", k.key.substr(std::string(section.prefix).size())) : k.doc_key;
      md << fmt::format("| {} | {} | {} | {} |\n", label, defaultText(k), rangeColumn(k), k.meaning);
    }
    if (std::string(section.prefix) == "controller.")
      md << "\n" << docs_text::kControllerOptions << controllerOptionsMarkdown();
  }
  md << "\n" << docs_text::kDisturbances << disturbanceKeysMarkdown();
  md << "\n" << docs_text::kSweepsAndSummary;
  return md.str();
}

}  // namespace fivelink::harness
