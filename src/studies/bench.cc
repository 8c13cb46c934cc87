// `fivelink bench`: bare MuJoCo step vs harness step timings and sweep throughput.
#include "studies/bench.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/bare_step_timer.h"
#include "harness/run/session.h"
#include "harness/sweep/sweep.h"
#include "model/robot_file.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Median ns per Session::step() over batches of a fresh session each, and
/// (when `bare` is given) per bare MuJoCo step (engine::timeBareSteps) on a
/// copy of the session's plant.
/// Batches in which the run ends are dropped.
/// When `setup_ms` is given, also the thread-CPU ms of each batch's setup as
/// a sweep run does it (the scenario parsed from its TOML table, then the
/// Session built from that parse).
void timeBatches(const Scenario& s, int batches, int steps, std::vector<double>& harness_ns,
                 std::vector<double>* bare_ns, const ControllerSource& controller = {},
                 std::vector<double>* setup_ms = nullptr) {
  for (int b = 0; b < batches; ++b) {
    const double s0 = engine::threadCpuNs();
    std::optional<Scenario> parsed;
    if (setup_ms) parsed = parseScenario(s.resolved, s.source);
    Session session(parsed ? *parsed : s, /*record_trace=*/true, /*record_snapshots=*/false, controller);
    if (setup_ms) setup_ms->push_back(1e-6 * (engine::threadCpuNs() - s0));
    if (!session.step()) continue;  // ctrl now holds the controller's torques
    double bare_batch = 0.0;
    if (bare_ns) {
      engine::Plant bare(session.plant());
      bare_batch = engine::timeBareSteps(bare, steps);
    }
    int done = 0;
    const double t0 = engine::threadCpuNs();
    while (done < steps) {
      ++done;
      if (!session.step()) break;
    }
    const double harness_batch = (engine::threadCpuNs() - t0) / steps;
    if (done < steps) continue;  // the run ended (fell): not a steady batch
    harness_ns.push_back(harness_batch);
    if (bare_ns) bare_ns->push_back(bare_batch);
  }
}

std::string sourcePath(const std::string& rel) {
  return common::dataPath(rel).string();
}

}  // namespace

StepTiming benchSteps(const Scenario& scenario, int batches, int steps_per_batch) {
  if (batches < 3 || batches > 10000 || steps_per_batch < 10 || steps_per_batch > 100000)
    throw std::invalid_argument(fmt::format(
        "bench: batches = {} must be in [3, 10000], steps per batch = {} in [10, 100000]",
        batches, steps_per_batch));
  // Long enough that a batch never reaches the scenario's end (in the table
  // too: each batch's setup parses it).
  config::Table table = scenario.resolved;
  setKey(table, "stop.duration", toml::value<double>(std::max(scenario.stop.duration, 1.0)));
  setKey(table, "stop.max_steps", toml::value<int64_t>(0));
  const Scenario s = parseScenario(table, scenario.source);

  StepTiming out;
  out.plant = model::loadRobot(s.plant.robot).params.name + "_" + s.plant.contact;
  out.scenario = s.name;
  out.controller = s.controller.type;
  out.steps_per_batch = steps_per_batch;
  std::vector<double> bare_ns, harness_ns, setup_ms;
  timeBatches(s, batches, steps_per_batch, harness_ns, &bare_ns, {}, &setup_ms);
  out.setup_ms = median(setup_ms);
  if (harness_ns.size() < 3)
    throw std::runtime_error(fmt::format(
        "bench: scenario '{}' ({}) ends within {} steps of its start in {} of {} batches; "
        "bench needs a scenario that holds for a batch",
        s.name, s.source, steps_per_batch + 1, batches - static_cast<int>(harness_ns.size()),
        batches));
  out.batches = static_cast<int>(harness_ns.size());
  out.mj_step_ns = median(bare_ns);
  out.harness_step_ns = median(harness_ns);
  out.ratio = out.harness_step_ns / out.mj_step_ns;

  // The same harness step with a zero-torque controller: the harness's own
  // share (state map, contacts, metrics, stop checks, trace row).
  Scenario passive = s;
  passive.controller.type = "passive";
  passive.controller.options = toml::table{};
  {  // start where the real controller starts (a builder may choose the state)
    const Session probe(s, false, false);
    const model::Leg stance = s.initial.stance == "left" ? model::Leg::kLeft : model::Leg::kRight;
    const model::FloatingState x0 = probe.plant().state(stance);
    passive.initial.theta = x0.theta;
    passive.initial.dtheta = x0.dtheta;
    passive.initial.base_x = x0.p_W_base.x();
  }
  std::vector<double> passive_ns;
  timeBatches(passive, batches, steps_per_batch, passive_ns, nullptr);
  if (passive_ns.size() >= 3) out.passive_step_ns = median(passive_ns);
  return out;
}

ThroughputTiming benchSweep(const std::string& scenario_path, int runs, double duration, int jobs) {
  if (runs < 1 || runs > 100000)
    throw std::invalid_argument(fmt::format("bench: sweep runs = {} must be in [1, 100000]", runs));
  toml::table sweep;
  sweep.insert("base", fs::absolute(scenario_path).string());
  sweep.insert("name", "bench_throughput");
  sweep.insert("seed", 1);
  sweep.insert("set", toml::table{{"stop", toml::table{{"duration", duration}}}});
  toml::array values;  // record.trace_every only matters when a trace is written
  for (int i = 0; i < runs; ++i) values.push_back(1 + i);
  toml::array axes;
  axes.push_back(toml::table{{"key", "record.trace_every"}, {"values", values}});
  sweep.insert("axis", axes);
  const SweepSpec spec = parseSweep(sweep, "(bench sweep)");
  SweepOptions o;
  o.jobs = jobs;
  o.progress = false;
  timespec c0{}, c1{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
  const SweepOutcome r = runSweep(spec, o);
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
  ThroughputTiming t;
  t.jobs = r.jobs;
  t.runs = static_cast<int64_t>(r.table.rows.size());
  t.duration_s = duration;
  t.wall_s = r.wall_s;
  t.runs_per_s = r.wall_s > 0 ? static_cast<double>(t.runs) / r.wall_s : 0.0;
  t.cpu_s = static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
  return t;
}

BenchReport runBench(const BenchOptions& options) {
  std::vector<std::string> scenarios = options.scenarios;
  if (scenarios.empty())
    scenarios = {sourcePath("bench/scenarios/dehghani_stand.toml"),
                 sourcePath("scenarios/baseline_muwu_stand.toml"),
                 sourcePath("scenarios/dehghani_nominal.toml"),
                 sourcePath("scenarios/dehghani_hunt_crossley.toml")};
  BenchReport report;
  for (const auto& path : scenarios)
    report.steps.push_back(benchSteps(loadScenario(path), options.batches, options.steps_per_batch));
  const std::string sweep_scenario = options.sweep_scenario.empty()
                                         ? sourcePath("scenarios/baseline_muwu_stand.toml")
                                         : options.sweep_scenario;
  for (int jobs : options.jobs)
    report.sweeps.push_back(
        benchSweep(sweep_scenario, options.sweep_runs, options.sweep_duration, jobs));
  if (!options.scale_runs.empty()) {
    report.sweep_scale =
        benchSweepScale(sweep_scenario, options.scale_runs, options.scale_duration, options.scale_jobs);
    const std::string name = loadScenario(sweep_scenario).name;
    for (const auto& s : report.steps)
      if (s.scenario == name && s.mj_step_ns > 0)
        report.sweep_scale->overhead_mj_steps = 1e3 * report.sweep_scale->overhead_us_per_run / s.mj_step_ns;
  }
  return report;
}

nlohmann::json BenchReport::toJson() const {
  nlohmann::json j;
  j["plants"] = nlohmann::json::array();
  for (const auto& s : steps)
    j["plants"].push_back({{"plant", s.plant},
                           {"scenario", s.scenario},
                           {"controller", s.controller},
                           {"mj_step_ns", s.mj_step_ns},
                           {"harness_step_ns", s.harness_step_ns},
                           {"ratio", s.ratio},
                           {"passive_step_ns", s.passive_step_ns},
                           {"target_ratio", kTargetRatio},
                           {"setup_ms", s.setup_ms},
                           {"setup_mj_steps", s.setupSteps()},
                           {"target_setup_mj_steps", kTargetSetupSteps},
                           {"batches", s.batches},
                           {"steps_per_batch", s.steps_per_batch}});
  j["sweep_throughput"] = nlohmann::json::array();
  for (const auto& t : sweeps)
    j["sweep_throughput"].push_back({{"jobs", t.jobs},
                                     {"runs", t.runs},
                                     {"duration_s", t.duration_s},
                                     {"wall_s", t.wall_s},
                                     {"runs_per_s", t.runs_per_s},
                                     {"cpu_s", t.cpu_s},
                                     {"cpus_used", t.wall_s > 0 ? t.cpu_s / t.wall_s : 0.0}});
  double setup_max = 0.0, setup_steps_max = 0.0, ratio_max = 0.0;
  for (const auto& s : steps) {
    setup_max = std::max(setup_max, s.setup_ms);
    setup_steps_max = std::max(setup_steps_max, s.setupSteps());
    ratio_max = std::max(ratio_max, s.ratio);
  }
  j["setup_ms"] = setup_max;  // the slowest plant row's per-run setup
  j["setup_mj_steps"] = setup_steps_max;  // the largest row's setup over its bare mj_step
  j["target_setup_mj_steps"] = kTargetSetupSteps;
  j["max_ratio"] = ratio_max;
  if (sweep_scale) j["sweep_scale"] = sweep_scale->toJson();
  if (const auto sc = scaling()) {
    j["sweep_scaling"] = {{"jobs", sc->jobs},
                          {"speedup", sc->speedup},
                          {"cpus_used", sc->cpus_used},
                          {"target_speedup", kTargetScalingPerCpu * sc->cpus_used},
                          {"speedup_per_cpu", sc->cpus_used > 0 ? sc->speedup / sc->cpus_used : 0.0}};
  }
  return j;
}

std::optional<BenchReport::Scaling> BenchReport::scaling() const {
  const ThroughputTiming* one = nullptr;
  const ThroughputTiming* most = nullptr;
  for (const auto& t : sweeps) {
    if (t.jobs == 1) one = &t;
    if (!most || t.jobs > most->jobs) most = &t;
  }
  if (!one || !most || most->jobs < 2 || one->runs_per_s <= 0 || most->wall_s <= 0) return std::nullopt;
  return Scaling{most->jobs, most->runs_per_s / one->runs_per_s, most->cpu_s / most->wall_s};
}

std::string BenchReport::text() const {
  std::string out = fmt::format("{:<24} {:<12} {:>11} {:>16} {:>7} {:>18} {:>9} {:>14}\n", "plant",
                                "controller", "mj_step ns", "harness step ns", "ratio",
                                "passive step ns", "setup ms", "setup mj_steps");
  for (const auto& s : steps)
    out += fmt::format("{:<24} {:<12} {:>11.0f} {:>16.0f} {:>7.3f} {:>18.0f} {:>9.3f} {:>14.0f}{}{}\n", s.plant,
                       s.controller, s.mj_step_ns, s.harness_step_ns, s.ratio, s.passive_step_ns,
                       s.setup_ms, s.setupSteps(),
                       s.ratio <= kTargetRatio ? "" : fmt::format("  (target ratio <= {})", kTargetRatio),
                       s.setupSteps() <= kTargetSetupSteps
                           ? ""
                           : fmt::format("  (target setup <= {:.0f} mj_steps)", kTargetSetupSteps));
  out += fmt::format("target: harness step <= {} x bare mj_step; per-run setup <= {:.0f} bare mj_steps\n",
                     kTargetRatio, kTargetSetupSteps);
  for (const auto& t : sweeps)
    out += fmt::format(
        "sweep throughput, {} job{}: {:.1f} runs/s ({} runs of {} s in {:.2f} s wall, {:.2f} s CPU = "
        "{:.2f} CPUs busy)\n",
        t.jobs, t.jobs == 1 ? "" : "s", t.runs_per_s, t.runs, t.duration_s, t.wall_s, t.cpu_s,
        t.wall_s > 0 ? t.cpu_s / t.wall_s : 0.0);
  if (const auto sc = scaling())
    out += fmt::format("sweep scaling, {} jobs over 1: {:.2f}x with {:.2f} CPUs used (target >= {:.2f}x = {} x CPUs)\n",
                       sc->jobs, sc->speedup, sc->cpus_used, kTargetScalingPerCpu * sc->cpus_used,
                       kTargetScalingPerCpu);
  if (sweep_scale && sweep_scale->points.size() == 2) {
    const SweepScaleTiming& sc = *sweep_scale;
    out += fmt::format(
        "sweep scale, {} jobs, runs of {} s: overhead outside the runs {:.0f} us/run ({:.0f} bare mj_steps); "
        "peak RSS {:.1f} MB at {} runs, {:.1f} MB at {} runs (x{:.3f}, {:.0f} B per further run; "
        "exact percentiles may take {:.0f} B){}\n",
        sc.jobs, sc.duration_s, sc.overhead_us_per_run, sc.overhead_mj_steps, sc.points[0].peak_rss_mb,
        sc.points[0].runs, sc.points[1].peak_rss_mb, sc.points[1].runs, sc.rss_ratio, sc.bytes_per_extra_run,
        sc.percentile_bytes_per_run, sc.peak_reset ? "" : " (peak RSS not resettable: process peaks)");
  }
  return out;
}

StepCost timeSessionSteps(const Scenario& scenario, const ControllerSource& controller, int batches,
                          int steps) {
  if (batches < 3 || batches > 10000 || steps < 10 || steps > 100000)
    throw std::invalid_argument(fmt::format(
        "bench: batches = {} must be in [3, 10000], steps per batch = {} in [10, 100000]", batches, steps));
  Scenario s = scenario;  // long enough that a batch never reaches the end
  s.stop.duration = std::max(s.stop.duration, 1.0);
  s.stop.max_steps = 0;
  std::vector<double> bare_ns, harness_ns;
  timeBatches(s, batches, steps, harness_ns, &bare_ns, controller);
  if (harness_ns.size() < 3)
    throw std::runtime_error(fmt::format("bench: scenario '{}' ends within {} steps in {} of {} batches",
                                         s.name, steps + 1, batches - static_cast<int>(harness_ns.size()),
                                         batches));
  StepCost c;
  c.batches = static_cast<int>(harness_ns.size());
  c.steps_per_batch = steps;
  c.bare_step_ns = median(bare_ns);
  c.harness_step_ns = median(harness_ns);
  c.ratio = c.harness_step_ns / c.bare_step_ns;
  return c;
}

}  // namespace fivelink::harness
