// `fivelink suite [--out DIR] [--scenarios DIR] [--no-render]`: the main job.
// Runs every scenarios/*.toml with `suite = true`, writes each run's folder
// (with renders) under DIR, prints one results table, writes DIR/suite.json,
// then the report DIR/index.html (scripts/report.py) and prints its path.
// Exit code 1 when the report fails; falls and divergences are results, and
// each scenario may say whether it is expected to fall. The job itself is
// studies/suite.h; this file is its command line.
#include <memory>

#include "command_registry.h"
#include "studies/suite.h"

namespace {

std::function<int()> setupSuite(CLI::App& app) {
  auto args = std::make_shared<fivelink::harness::SuiteOptions>();
  CLI::App* sub = app.add_subcommand("suite", "Run the default scenario suite (the main job)");
  sub->add_option("--out", args->out, "Output directory (default renders/)");
  sub->add_option("--scenarios", args->scenarios, "Scenario directory (default: the data folder's scenarios/)")->check(CLI::ExistingDirectory);
  sub->add_flag("--no-render", args->no_render, "Skip frames and stick diagrams");
  sub->add_flag("--quiet", args->quiet, "Only the final table");
  sub->add_flag("--no-sweeps", args->no_sweeps, "Skip scenarios/suite_sweeps/*.toml");
  sub->add_flag("--no-maps", args->no_maps, "Skip the robustness maps (scenarios/suite_maps/*.toml) and the Poincare domain");
  sub->add_flag("--no-front", args->no_front, "Skip the gait front (DIR/gait_front/front.json)");
  sub->add_flag("--no-cards", args->no_cards, "Skip the leaderboard of robustness cards (DIR/cards/)");
  sub->add_option("--jobs", args->jobs, "Worker threads for the sweeps")->check(CLI::Range(1, 256));
  return [args]() { return fivelink::harness::runSuite(*args); };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("suite", setupSuite);
