// `fivelink bench [--json]`: per plant, median ns per bare mj_step and per
// harness step and their ratio (target <= 1.2), the per-run setup (target
// <= 1 ms); sweep throughput with 1 and 2 jobs and their scaling (target >=
// 0.9 x the CPUs used); the sweep-scale row (overhead per run outside the
// runs, peak RSS at two run counts); the Python module's rows when it is
// built (studies/python_bench.h). Machine output (--json) on stdout.
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_registry.h"
#include "harness/sweep/sweep.h"
#include "studies/bench.h"
#include "studies/python_bench.h"

namespace {

struct BenchArgs {
  bool json = false;
  fivelink::harness::BenchOptions options;
};

std::function<int()> setupBench(CLI::App& parent) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = parent.add_subcommand(
      "bench", "Time bare mj_step vs the harness step per plant, and sweep throughput");
  cmd->add_flag("--json", args->json, "print the results as JSON on stdout");
  cmd->add_option("--scenario", args->options.scenarios,
                  "scenario(s) to time (default: bench/scenarios/dehghani_stand.toml, "
                  "scenarios/baseline_muwu_stand.toml, scenarios/dehghani_nominal.toml, "
                  "scenarios/dehghani_hunt_crossley.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--batches", args->options.batches, "timed batches per plant (median)")
      ->check(CLI::Range(3, 10000));
  cmd->add_option("--steps", args->options.steps_per_batch, "steps per batch")
      ->check(CLI::Range(10, 100000));
  cmd->add_option("--sweep-runs", args->options.sweep_runs, "runs per throughput sweep (default 200)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--sweep-duration", args->options.sweep_duration,
                  "simulated seconds per throughput run")
      ->check(CLI::Range(0.01, 60.0));
  cmd->add_option("--scale-runs", args->options.scale_runs,
                  "the sweep-scale row's two run counts (default 500 2500; 0 0 = no row)")
      ->expected(2)
      ->check(CLI::Range(int64_t{0}, int64_t{1000000}));
  return [args]() {
    if (args->options.scale_runs == std::vector<int64_t>{0, 0}) args->options.scale_runs.clear();
    fivelink::harness::tuneAllocatorForSweeps();  // as `fivelink sweep` does
    const fivelink::harness::BenchReport r = fivelink::harness::runBench(args->options);
    // The Python module's rows, beside the C++ rows (python_bench.h).
    const fivelink::harness::PythonBench py =
        fivelink::harness::runPythonBench(args->options.batches, args->options.steps_per_batch);
    if (args->json) {
      nlohmann::json j = r.toJson();
      j["python"] = py.ran ? py.report : nlohmann::json{{"not_run", py.why_not}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << r.text() << py.text();
    }
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("bench", setupBench);
