#pragma once
/// `fivelink bench`: per plant, the median wall time of a bare mj_step and of
/// a harness step (Session::step(): state map, controller compute, torque
/// write, mj_step, contact read, metrics, stop checks and trace-row
/// recording — exactly what runScenario does per step), their ratio, and the
/// sweep throughput (runs/s) with 1 and 2 jobs on a short scenario, and the
/// sweep-scale row (sweep_scale_bench.h: per-run overhead outside the runs,
/// peak RSS at two run counts).
///
/// Targets (BenchReport): every C++ controller row <= 1.2 x bare mj_step,
/// per-run setup <= 60 bare mj_steps of the same row (setup_ms over
/// mj_step_ns, both timed in the same batches), and N-job sweep throughput over 1-job >= 0.9 x
/// cpus_used of the N-job sweep.
///
/// Method: each batch builds a fresh Session from the scenario's initial
/// state (feet on the ground), takes one harness step (so ctrl holds the
/// controller's torques), copies the plant, then times `steps_per_batch`
/// bare mj_steps on the copy (ctrl held) and `steps_per_batch` harness steps
/// on the session; the two are interleaved per batch so machine load hits
/// both alike. Times are the calling thread's CPU time
/// (CLOCK_THREAD_CPUTIME_ID), so other processes on a shared machine do not
/// inflate them; the result is the median over batches of ns per step.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/config/scenario.h"
#include "harness/run/session.h"
#include "studies/sweep_scale_bench.h"

namespace fivelink::harness {

struct StepTiming {
  std::string plant;       ///< e.g. "muwu2004_rigid"
  std::string scenario;    ///< scenario name driving the plant
  std::string controller;  ///< controller type
  double mj_step_ns = 0.0;       ///< median ns per bare mj_step
  double harness_step_ns = 0.0;  ///< median ns per Session::step()
  double ratio = 0.0;            ///< harness / bare
  /// Median thread-CPU ms of one run's setup, as a sweep run does it: the
  /// scenario parsed from its TOML table, then the Session built (a copy of
  /// the compiled model with the scenario's edits, the controller, the
  /// observers with their buffers reserved). The first batch compiles the
  /// MJCF; the median is over all batches.
  double setup_ms = 0.0;
  /// setup_ms in bare mj_steps of this row: 1e6 setup_ms / mj_step_ns.
  double setupSteps() const { return mj_step_ns > 0 ? 1e6 * setup_ms / mj_step_ns : 0.0; }
  /// Median ns per Session::step() with controller.type = "passive" (zero
  /// torque): the harness's own share without the controller; 0 if the
  /// passive run falls within a batch in most batches.
  double passive_step_ns = 0.0;
  int batches = 0, steps_per_batch = 0;
};

struct ThroughputTiming {
  int jobs = 1;
  int64_t runs = 0;
  double duration_s = 0.0;  ///< simulated seconds per run
  double wall_s = 0.0;
  double runs_per_s = 0.0;
  /// Process CPU time during the sweep (s). cpu_s / wall_s far below `jobs`
  /// means the machine was busy with other work, not that the pool is serial.
  double cpu_s = 0.0;
};

struct BenchOptions {
  /// Scenarios to time (default: the two standing baselines, the law (40)
  /// walk and the walk on the harness's Hunt-Crossley ground).
  std::vector<std::string> scenarios;
  int batches = 41;           ///< [3, 10000]
  int steps_per_batch = 100;  ///< [10, 100000]
  /// Sweep throughput: `sweep_runs` runs of `sweep_duration` s of
  /// `sweep_scenario` (default scenarios/baseline_muwu_stand.toml), per job count.
  std::string sweep_scenario;
  int sweep_runs = 200;
  double sweep_duration = 0.25;
  std::vector<int> jobs{1, 2};
  /// Sweep-scale row: two run counts (empty: no row) of `scale_duration` s
  /// runs of sweep_scenario on `scale_jobs` threads.
  std::vector<int64_t> scale_runs{500, 2500};
  double scale_duration = 0.02;
  int scale_jobs = 2;
};

struct BenchReport {
  std::vector<StepTiming> steps;
  std::vector<ThroughputTiming> sweeps;
  std::optional<SweepScaleTiming> sweep_scale;
  /// Target of every C++ controller row: harness step <= 1.2 x bare mj_step.
  static constexpr double kTargetRatio = 1.2;
  /// Target of the per-run setup of every row, in bare mj_steps of that row
  /// (StepTiming::setupSteps()).
  static constexpr double kTargetSetupSteps = 60.0;
  /// Target of the sweep scaling: runs/s with N jobs over runs/s with 1 job
  /// >= 0.9 x the CPUs the N-job sweep got (cpus_used = CPU time / wall time).
  static constexpr double kTargetScalingPerCpu = 0.9;
  /// Runs/s of the sweep with the most jobs over the 1-job sweep, and the
  /// CPUs that sweep got (its process CPU time over its wall time).
  struct Scaling {
    int jobs = 0;
    double speedup = 0.0, cpus_used = 0.0;
  };
  std::optional<Scaling> scaling() const;
  nlohmann::json toJson() const;
  std::string text() const;  ///< human-readable table
};

/// Step timings of one scenario (its plant and controller).
StepTiming benchSteps(const Scenario& scenario, int batches, int steps_per_batch);
/// Throughput of a sweep of `runs` identical runs (axis record.trace_every,
/// which changes nothing when no files are written) of `duration` s.
ThroughputTiming benchSweep(const std::string& scenario_path, int runs, double duration, int jobs);
BenchReport runBench(const BenchOptions& options);

/// Cost of a harness step with a given controller (the Python module's
/// bench): median thread-CPU ns per bare engine step and per Session::step()
/// (trace recorded), timed as `fivelink bench` does: each batch builds a
/// fresh session, takes one step, then times `steps` bare engine steps on a
/// copy of its plant and `steps` session steps. Batches in which the run
/// ends are dropped.
struct StepCost {
  double bare_step_ns = 0.0, harness_step_ns = 0.0, ratio = 0.0;
  int batches = 0, steps_per_batch = 0;
};
StepCost timeSessionSteps(const Scenario& scenario, const ControllerSource& controller, int batches,
                          int steps);

}  // namespace fivelink::harness
