// `fivelink keys --markdown` (hidden): prints docs/scenarios.md, generated
// from the scenario key table. Regenerate the checked-in page with
//   build/fivelink keys --markdown > docs/scenarios.md
#include <iostream>

#include "command_registry.h"
#include "harness/scenario_keys.h"

namespace {

std::function<int()> setupKeys(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("keys", "Scenario key reference");
  sub->group("");  // hidden from --help
  sub->add_flag("--markdown", *markdown, "Print docs/scenarios.md")->required();
  return [markdown]() {
    std::cout << fivelink::harness::scenarioKeysMarkdown();
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("keys", setupKeys);
