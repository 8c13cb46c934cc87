// docs/scenarios.md: the key tables generated from scenarioKeys() (their
// columns by config/key_spec.h, as every key row's), between
// the hand-written parts of harness/scenario_docs_text.h.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "config/key_spec.h"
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

/// The range column of a key row; `controller.type` lists the built-in types
/// of the registry (a user's own registered type is allowed too).
std::string rangeColumn(const ScenarioKey& k) {
  if (k.key != "controller.type") return config::keyRangeText(k);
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
    for (const controllers::OptionKey& k : type.options)
      md << fmt::format("| `{}` | {} | {} | {} |\n", k.key, config::keyDefaultText(k), config::keyRangeText(k),
                        k.meaning);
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
      md << fmt::format("| {} | {} | {} | {} |\n", label, config::keyDefaultText(k), rangeColumn(k), k.meaning);
    }
    if (std::string(section.prefix) == "controller.")
      md << "\n" << docs_text::kControllerOptions << controllerOptionsMarkdown();
  }
  md << "\n" << docs_text::kDisturbances << disturbanceKeysMarkdown();
  md << "\n" << docs_text::kSweepsAndSummary;
  return md.str();
}

}  // namespace fivelink::harness
