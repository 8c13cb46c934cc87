#pragma once
/// The sweep-scale row of `fivelink bench`: what a sweep costs beyond its
/// runs, and how its memory grows with the run count.
///
/// Method: two sweeps (the smaller first) of `runs` short runs of a scenario
/// (a Monte Carlo over plant.friction in [0.99, 1.01]), each written
/// to a scratch folder as `fivelink sweep --out` does (journal, results.csv
/// and summary.json streamed, no rows kept), on `jobs` threads.
///   - overhead per run: (process CPU of the sweep − thread CPU inside the
///     runs themselves, runScenario) / runs: building and parsing each run's
///     scenario, its row, the journal write, and the outputs read back from
///     the journal at the end;
///   - peak RSS: /proc/self/status VmHWM after resetting it to the current
///     RSS (/proc/self/clear_refs) just before each sweep. Freed memory stays
///     in the heap (tuneAllocatorForSweeps), so the larger sweep's peak minus
///     the smaller's is the memory the further runs need.
/// Nothing is compared with a target here: a slow machine must not fail.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

struct SweepScalePoint {
  int64_t runs = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;      ///< process CPU time of the sweep
  double run_cpu_s = 0.0;  ///< summed thread CPU time inside runScenario
  double peak_rss_mb = 0.0;
};

struct SweepScaleTiming {
  int jobs = 1;
  double duration_s = 0.0;             ///< simulated seconds per run
  std::vector<SweepScalePoint> points;  ///< ascending run counts
  bool peak_reset = false;             ///< VmHWM could be reset before each sweep
  int metric_columns = 0;              ///< metric columns of the summary (percentile arrays)
  /// At the larger count: (cpu_s − run_cpu_s) / runs, µs.
  double overhead_us_per_run = 0.0;
  /// The same in bare mj_steps of the bench's step row for this scenario,
  /// measured in the same run (0 when the bench has no such row).
  double overhead_mj_steps = 0.0;
  /// Peak RSS of the larger sweep over the smaller one's.
  double rss_ratio = 0.0;
  /// (peak₂ − peak₁) / (runs₂ − runs₁), bytes.
  double bytes_per_extra_run = 0.0;
  /// What exact percentiles may hold per run: 8 bytes × metric_columns.
  double percentile_bytes_per_run = 0.0;
  nlohmann::json toJson() const;
};

/// `run_counts`: two ascending counts in [1, 1000000]; throws
/// std::invalid_argument naming the bad value.
SweepScaleTiming benchSweepScale(const std::string& scenario_path, const std::vector<int64_t>& run_counts,
                                 double duration, int jobs);

}  // namespace fivelink::harness
