// The `fivelink` command line: parse flags, dispatch to one subcommand.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>

#include "command_registry.h"

int main(int argc, char** argv) {
  CLI::App app{"fivelink: validation harness for planar five-link biped control"};
  app.require_subcommand(1);
  auto& registry = fivelink::cli::commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<std::string, std::function<int()>> runners;
  for (auto& entry : registry) runners[entry.name] = entry.setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto* sub : app.get_subcommands()) {
      auto it = runners.find(sub->get_name());
      if (it != runners.end()) return it->second();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fivelink: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
