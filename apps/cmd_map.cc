// `fivelink map MAP.toml --out DIR [--jobs N]`: one robustness map (a
// two-axis sweep with a [map] table, studies/robustness_map.h): DIR/NAME/
// (the sweep), DIR/NAME.json and DIR/NAME.png. `fivelink map --domain --out
// DIR`: the Poincaré domain against the engine, DIR/poincare_domain.{json,png}.
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_registry.h"
#include "harness/output/output_files.h"
#include "harness/sweep/sweep.h"
#include "studies/poincare_domain.h"
#include "studies/robustness_map.h"

namespace {

struct MapArgs {
  std::string map_file, out_dir;
  int jobs = 2;
  bool domain = false;
};

std::function<int()> setupMap(CLI::App& parent) {
  auto args = std::make_shared<MapArgs>();
  auto* cmd = parent.add_subcommand(
      "map", "Draw one robustness map (scenarios/suite_maps/*.toml), or with --domain the Poincare domain vs the engine");
  cmd->add_option("map", args->map_file, "map file (TOML)")->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out_dir, "output folder (NAME/, NAME.json, NAME.png)")->required();
  cmd->add_option("--jobs,-j", args->jobs, "worker threads")->check(CLI::Range(1, 1024));
  cmd->add_flag("--domain", args->domain, "the Poincare domain of the committed gait on three grounds");
  return [args]() {
    using namespace fivelink::harness;
    if (!args->domain && args->map_file.empty()) {
      std::fprintf(stderr, "fivelink map: give a map file or --domain\n");
      return 2;  // usage (docs/cli.md)
    }
    tuneAllocatorForSweeps();
    if (args->domain) {
      ensureDirectory(args->out_dir);
      DomainOptions o;
      o.jobs = args->jobs;
      o.out_dir = args->out_dir;
      std::cout << runPoincareDomain(o).text;
      return 0;
    }
    MapOptions o;
    o.out_dir = args->out_dir;
    o.jobs = args->jobs;
    // Read and check the map file before anything is written (a bad file
    // leaves no output folder behind).
    const MapSpec spec = loadMap(args->map_file);
    ensureDirectory(args->out_dir);
    const MapOutcome m = runMap(spec, o);
    std::cout << mapTableHeader() << m.text;
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("map", setupMap);
