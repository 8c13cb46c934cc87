// `fivelink keys`: prints the scenario key reference (docs/scenarios.md,
// generated from the scenario key table and the registries). `--markdown`
// prints the same (its older spelling). `--update-docs` rewrites, under the
// data root (the source folder for build/fivelink), docs/scenarios.md and
// every generated list in the docs (studies/catalog.h):
//   build/fivelink keys --update-docs
#include <cstdio>
#include <iostream>

#include "command_registry.h"
#include "common/data_paths.h"
#include "harness/config/scenario_keys.h"
#include "harness/output/output_files.h"
#include "studies/catalog.h"

namespace {

struct KeysArgs {
  bool markdown = false, update_docs = false;
};

/// Rewrites the generated pages and blocks under the data root; prints each file changed.
int updateDocs() {
  using namespace fivelink;
  const std::string scenarios_md = common::dataPath("docs/scenarios.md").string();
  int changed = 0;
  auto write = [&changed](const std::string& path, const std::string& old_text, const std::string& new_text) {
    if (old_text == new_text) return;
    harness::writeFileAtomic(path, new_text);
    std::fprintf(stderr, "keys: updated %s\n", path.c_str());
    ++changed;
  };
  write(scenarios_md, harness::readText(scenarios_md), harness::scenarioKeysMarkdown());
  for (const std::string& rel : harness::filesWithGeneratedBlocks()) {
    const std::string path = common::dataPath(rel).string();
    const std::string text = harness::readText(path);
    write(path, text, harness::withGeneratedBlocks(text, path));
  }
  if (changed == 0) std::fprintf(stderr, "keys: every generated page is up to date\n");
  return 0;
}

std::function<int()> setupKeys(CLI::App& app) {
  auto args = std::make_shared<KeysArgs>();
  CLI::App* sub = app.add_subcommand("keys", "Print the scenario key reference (docs/scenarios.md)");
  sub->add_flag("--markdown", args->markdown, "the same as without it (the page is Markdown)");
  sub->add_flag("--update-docs", args->update_docs,
                "rewrite docs/scenarios.md and the generated lists in docs/ under the data root");
  return [args]() {
    if (args->update_docs) return updateDocs();
    std::cout << fivelink::harness::scenarioKeysMarkdown();
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("keys", setupKeys);
