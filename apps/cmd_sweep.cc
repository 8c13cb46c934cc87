// `fivelink sweep SWEEP.toml --out DIR [--jobs N] [--shard K/N] [--resume]`:
// run a sweep (or one shard of it) in parallel, journalling every finished run;
// writes DIR/results.csv, summary.json and sweep.json.
#include <cstdio>
#include <memory>

#include "command_registry.h"
#include "harness/sweep/sweep.h"

namespace {

struct SweepArgs {
  std::string sweep_file, out_dir, shard = "1/1";
  int jobs = 0;
  bool no_progress = false, resume = false;
};

std::function<int()> setupSweep(CLI::App& parent) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = parent.add_subcommand(
      "sweep",
      "Run a sweep (base scenario x grid/list axes x Monte Carlo) in parallel; "
      "see scenarios/sweeps/ and docs/cluster.md");
  cmd->add_option("sweep", args->sweep_file, "sweep file (TOML)")->required()->check(
      CLI::ExistingFile);
  cmd->add_option("--out", args->out_dir, "output folder (results.csv, summary.json, sweep.json)")
      ->required();
  cmd->add_option("--jobs,-j", args->jobs, "worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--shard", args->shard,
                  "run only indices with index % N == K-1 (K is 1-based); join the "
                  "shard folders with `fivelink merge`");
  cmd->add_flag("--no-progress", args->no_progress, "no progress line on stderr");
  cmd->add_flag("--resume", args->resume,
                "continue the same sweep (and shard) in --out: rerun only the runs missing "
                "from its journal");
  return [args]() {
    using namespace fivelink::harness;
    const ShardSpec shard = ShardSpec::parse(args->shard);
    tuneAllocatorForSweeps();
    const SweepSpec spec = loadSweep(args->sweep_file);
    SweepOptions options;
    options.out_dir = args->out_dir;
    options.jobs = args->jobs;
    options.shard = shard;
    options.progress = !args->no_progress;
    options.resume = args->resume;
    options.keep_rows = false;  // the rows are in DIR/results.csv; memory stays flat
    const SweepOutcome out = runSweep(spec, options);
    const nlohmann::json& counts = out.summary["status_counts"];
    if (out.resumed > 0)
      std::printf("sweep %s shard %s: %lld runs taken from the journal, %lld run now\n", spec.name.c_str(),
                  shard.str().c_str(), static_cast<long long>(out.resumed),
                  static_cast<long long>(out.runs) - static_cast<long long>(out.resumed));
    std::printf("sweep %s shard %s: %lld runs (of %lld): %lld completed, %lld fell, %lld diverged, %lld error; "
                "survival %.3f, %.2f s wall on %d jobs -> %s\n",
                spec.name.c_str(), shard.str().c_str(),
                static_cast<long long>(out.runs),
                static_cast<long long>(spec.runCount()), counts.value("completed", 0LL),
                counts.value("fell", 0LL), counts.value("diverged", 0LL), counts.value("error", 0LL),
                out.summary["survival_rate"].get<double>(), out.wall_s, out.jobs,
                args->out_dir.c_str());
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("sweep", setupSweep);
