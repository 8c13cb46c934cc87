// `fivelink suite [--out DIR] [--scenarios DIR] [--no-render]`: the main job.
// Runs every scenarios/*.toml with `suite = true`, writes each run's folder
// (with renders) under DIR, prints one results table and writes
// DIR/suite.json. Exit code 1 when a run errors (divergence / bad input);
// falls are results, and each scenario may say whether it is expected to fall.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "command_registry.h"
#include "harness/output_files.h"
#include "harness/runner.h"

namespace fs = std::filesystem;

namespace {

struct SuiteArgs {
  std::string out = "renders";
  std::string scenarios = std::string(FIVELINK_SOURCE_DIR) + "/scenarios";
  bool no_render = false, quiet = false;
};

std::function<int()> setupSuite(CLI::App& app) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* sub = app.add_subcommand("suite", "Run the default scenario suite (the main job)");
  sub->add_option("--out", args->out, "Output directory (default renders/)");
  sub->add_option("--scenarios", args->scenarios, "Scenario directory")->check(CLI::ExistingDirectory);
  sub->add_flag("--no-render", args->no_render, "Skip frames and stick diagrams");
  sub->add_flag("--quiet", args->quiet, "Only the final table");
  return [args]() {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(args->scenarios))
      if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    fivelink::harness::ensureDirectory(args->out);
    nlohmann::json table = nlohmann::json::array();
    int errors = 0;
    std::string text = fmt::format("{:<34} {:>6} {:>9} {:>6} {:>8}  {}\n", "scenario", "fell",
                                   "sim [s]", "steps", "RTF", "note");
    for (const fs::path& f : files) {
      const fivelink::harness::Scenario s = fivelink::harness::loadScenario(f.string());
      if (!s.suite) continue;
      if (!args->quiet) std::fprintf(stderr, "suite: running %s ...\n", s.name.c_str());
      fivelink::harness::RunOptions opt;
      opt.out_dir = (fs::path(args->out) / s.name).string();
      opt.render = !args->no_render;
      opt.quiet = args->quiet;
      const fivelink::harness::RunResult r = fivelink::harness::runScenario(s, opt);
      if (!r.error.empty()) ++errors;
      const std::string note = !r.error.empty() ? r.error : r.fall_reason;
      text += fmt::format("{:<34} {:>6} {:>9.3f} {:>6} {:>8.1f}  {}\n", s.name, r.fell ? "yes" : "no",
                          r.duration_s, r.steps, r.real_time_factor, note);
      nlohmann::json row = r.summary();
      row["out_dir"] = opt.out_dir;
      table.push_back(row);
    }
    fivelink::harness::writeJsonAtomic((fs::path(args->out) / "suite.json").string(), table);
    fivelink::harness::writeFileAtomic((fs::path(args->out) / "suite.txt").string(), text);
    std::cout << text;
    return errors ? 1 : 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("suite", setupSuite);
