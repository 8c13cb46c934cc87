#pragma once
/// `fivelink sweep`: run the indices of a sweep (or of one shard) on the
/// shared parallel-for (common/parallel_for.h). Each run builds its own
/// engine::Plant inside runScenario(), so workers share nothing but the
/// read-only SweepSpec. Results depend only on the run index, never on the
/// thread or shard layout.
///
/// Memory: with an output folder a finished run's row goes to the journal
/// and nowhere else; at the end the rows are read back from the journal in
/// index order and streamed into results.csv and the summary statistics
/// (sweep_output_stream.h). What stays in memory per run is its index and
/// journal offset (16 bytes) and the completed runs' metric values that the
/// exact percentiles need (8 bytes per metric); the rows themselves only
/// with keep_rows.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/run/runner.h"
#include "harness/sweep/sweep_results.h"
#include "harness/sweep/sweep_spec.h"

namespace fivelink::harness {

using RunFunction = std::function<RunResult(const Scenario&, const RunOptions&)>;

struct SweepOptions {
  std::string out_dir;    ///< empty: write nothing
  int jobs = 0;           ///< worker threads, 0 = std::thread::hardware_concurrency()
  ShardSpec shard;        ///< 1/1 = the whole sweep
  bool progress = true;   ///< progress line on stderr (only when it is a TTY)
  RunFunction run;        ///< empty = runScenario (tests may inject a fake)
  bool resume = false;    ///< rerun only the indices missing from out_dir's journal
  bool replace = false;   ///< out_dir may hold another sweep (the main job's own folder)
  bool keep_rows = true;  ///< false: SweepOutcome::table holds no rows (memory flat in the run count)
};

struct SweepOutcome {
  SweepManifest manifest;
  ResultTable table;       ///< rows in index order (none when keep_rows is false)
  int64_t runs = 0;        ///< rows in the outputs (the table's rows when kept)
  nlohmann::json summary;  ///< sweepSummary(manifest, table)
  double wall_s = 0.0;     ///< wall time of the runs
  int jobs = 1;            ///< threads used
  int64_t resumed = 0;     ///< rows taken from the journal (resume), not run again
};

/// Validate the swept values (SweepError before any run), then run every
/// index of options.shard with RunOptions{out_dir = "", quiet, no plots, no
/// render}. A run that falls, diverges or throws std::runtime_error is a row
/// (fell / error); a ScenarioError (a bad swept value, e.g. a controller gain
/// the factory rejects) stops the sweep and throws SweepError naming the
/// sweep file, the run, its parameters and the value. With out_dir set, the
/// folder follows sweep_folder.h: locked, every finished run journalled at
/// once, then DIR/{results.csv, summary.json, sweep.json}; a journal write
/// that fails (a full disk) stops the sweep with std::runtime_error, keeping
/// the runs journalled so far for --resume. Calls tuneAllocatorForSweeps()
/// once per process.
SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options);

/// Process-wide glibc malloc tuning for many short runs: every run makes an
/// engine::Plant whose multi-MB MuJoCo data arena glibc would otherwise mmap
/// and unmap each time, so each run paid ~400 fresh page faults + zeroing
/// (60 % of the CPU time of a 0.01 s run, measured with perf). Keeping freed memory in the
/// heap (mmap threshold 64 MB, trim threshold 256 MB) cut the CPU time of
/// 64 such runs by 3x. runSweep() calls it once per process (so do
/// `fivelink sweep` and `fivelink bench`); a no-op elsewhere than glibc.
void tuneAllocatorForSweeps();

}  // namespace fivelink::harness
