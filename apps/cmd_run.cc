// `fivelink run SCENARIO.toml --out DIR [--render] [--quiet] [--json] [--strict]`
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "command_registry.h"
#include "controllers/walking/gait_prediction.h"
#include "harness/output/output_files.h"
#include "harness/run/runner.h"

namespace {

struct RunArgs {
  std::string scenario, out;
  bool render = false, quiet = false, json = false, no_plots = false, strict = false;
};

/// One warning line each: the gait fails its analysis; the plant departs
/// from the analysis's predictions (the audit's quantities outside their band).
void printAuditWarnings(const std::string& scenario, const fivelink::harness::RunResult& r) {
  if (!r.audit) return;
  if (!r.audit->analysis_failures.empty())
    std::fprintf(stderr, "fivelink: warning: %s: the gait fails its analysis on the plant's model: %s\n",
                 scenario.c_str(), fivelink::controllers::gaitFailureText(r.audit->analysis_failures).c_str());
  const std::string departs = fivelink::harness::auditWarning(*r.audit);
  if (!departs.empty()) std::fprintf(stderr, "fivelink: warning: %s: %s\n", scenario.c_str(), departs.c_str());
}

std::function<int()> setupRun(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run one scenario file on the MuJoCo plant");
  sub->add_option("scenario", args->scenario, "Scenario TOML file")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "Output directory (summary.json, trace.csv, ...)")->required();
  sub->add_flag("--render", args->render, "Write frames/NNNNN.png and stick.png");
  sub->add_flag("--quiet", args->quiet, "No progress or plot messages on stderr");
  sub->add_flag("--json", args->json, "Print summary.json to stdout");
  sub->add_flag("--no-plots", args->no_plots, "Skip the matplotlib plots");
  sub->add_flag("--strict", args->strict,
                "Refuse (exit 1) a walking gait that fails its analysis on the plant's model (gait analyze)");
  return [args]() {
    const fivelink::harness::Scenario s = fivelink::harness::loadScenario(args->scenario);
    namespace fs = std::filesystem;
    const bool out_existed = fs::exists(args->out);
    fivelink::harness::prepareOutputFolder(args->out);  // a bad --out fails before the run
    // summary.json says a run finished: an earlier run's must not outlive a
    // run that fails to write its outputs (a full disk).
    std::error_code ec;
    fs::remove(fs::path(args->out) / "summary.json", ec);
    fivelink::harness::RunOptions opt;
    opt.out_dir = args->out;
    opt.render = args->render;
    opt.quiet = args->quiet;
    opt.plots = !args->no_plots;
    opt.strict = args->strict;
    // A run refused at set-up (a bad gait file, say) leaves no output folder
    // behind: the one prepareOutputFolder made is removed while still empty.
    const fivelink::harness::RunResult r = [&] {
      try {
        return fivelink::harness::runScenario(s, opt);
      } catch (...) {
        std::error_code rm_ec;
        if (!out_existed && fs::is_empty(args->out, rm_ec)) fs::remove(args->out, rm_ec);
        throw;
      }
    }();
    if (args->json) {
      std::cout << r.summary().dump(2) << "\n";
    } else if (!args->quiet) {
      std::fprintf(stderr, "%s: %s after %.3f s (%d steps); wall %.2f s, of which stepping %.2f s "
                   "(real-time factor %.1f, stepping only) -> %s\n",
                   r.name.c_str(), toString(r.status), r.duration_s, r.steps, r.wall.total(), r.wall.stepping,
                   r.wall.stepping > 0 ? r.duration_s / r.wall.stepping : 0.0, args->out.c_str());
      if (!r.fall_detail.empty()) std::fprintf(stderr, "  %s\n", r.fall_detail.c_str());
      if (!r.error.empty()) std::fprintf(stderr, "  %s\n", r.error.c_str());
    }
    printAuditWarnings(args->scenario, r);
    // A fall or divergence is a result (outputs are written) but the run did
    // not succeed: one line on stderr and exit code 3.
    if (r.status != fivelink::harness::RunStatus::kCompleted) {
      std::fprintf(stderr, "fivelink: %s: scenario '%s' %s: %s\n", args->scenario.c_str(), r.name.c_str(),
                   toString(r.status), (r.error.empty() ? r.fall_detail : r.error).c_str());
      return 3;
    }
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("run", setupRun);
