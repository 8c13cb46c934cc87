// `fivelink list robots|controllers|disturbances|scenarios|maps [--json]`:
// what exists, one line each: name, where it comes from (built-in, a user's
// own file, a file path) and its one-line summary (studies/catalog.h). A file
// that does not load is listed with its error, and the exit code is 1.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>

#include "command_registry.h"
#include "studies/catalog.h"

namespace {

struct ListArgs {
  std::string what;
  bool json = false;
};

int runList(const ListArgs& args) {
  using namespace fivelink::harness;
  const std::vector<CatalogEntry> entries = catalogEntries(*catalogKindOf(args.what));
  if (args.json) {
    std::cout << catalogJson(entries).dump(2) << "\n";
  } else {
    size_t name_w = 0, source_w = 0;
    for (const CatalogEntry& e : entries) {
      name_w = std::max(name_w, e.name.size());
      source_w = std::max(source_w, e.source.size());
    }
    for (const CatalogEntry& e : entries)
      std::cout << fmt::format("{:<{}}  {:<{}}  {}\n", e.name, name_w, e.source, source_w,
                               e.problem.empty() ? e.summary : "does not load: " + e.problem);
  }
  bool all_load = true;
  for (const CatalogEntry& e : entries) {
    if (e.problem.empty()) continue;
    std::fprintf(stderr, "fivelink: error: %s\n", e.problem.c_str());
    all_load = false;
  }
  return all_load ? 0 : 1;
}

std::function<int()> setupList(CLI::App& app) {
  auto args = std::make_shared<ListArgs>();
  CLI::App* sub = app.add_subcommand(
      "list", "List robots, controller types, disturbance kinds, scenarios, maps or observers: name, source, summary");
  sub->add_option("what", args->what, "robots | controllers | disturbances | scenarios | maps | observers")
      ->required()
      ->check(CLI::IsMember(fivelink::harness::catalogKindNames()));
  sub->add_flag("--json", args->json, "print a JSON array of {name, source, builtin, summary} objects");
  return [args]() { return runList(*args); };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("list", setupList);
