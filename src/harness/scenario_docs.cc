// docs/scenarios.md: the key tables generated from scenarioKeys(), between
// the hand-written parts of harness/scenario_docs_text.h.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "harness/scenario_docs_text.h"
#include "harness/scenario_keys.h"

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
      md << fmt::format("| {} | {} | {} | {} |\n", label, defaultText(k), rangeText(k), k.meaning);
    }
    if (std::string(section.prefix) == "controller.") md << "\n" << docs_text::kControllerOptions;
  }
  md << "\n" << docs_text::kSweepsAndSummary;
  return md.str();
}

}  // namespace fivelink::harness
