// The sweep-scale bench row: per-run overhead outside the runs and peak RSS
// at two run counts.
#include "studies/sweep_scale_bench.h"

#include <time.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/sweep/sweep.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

double cpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// kB of a /proc/self/status field, 0 if unknown.
double statusKb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1));
  return 0.0;
}

bool resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

/// `runs` Monte Carlo samples of plant.friction in [0.99, 1.01]: the shape
/// of a large study (an axis would have its every value checked up front).
SweepSpec scaleSweep(const std::string& scenario_path, int64_t runs, double duration) {
  toml::table sweep;
  sweep.insert("base", fs::absolute(scenario_path).string());
  sweep.insert("name", "bench_sweep_scale");
  sweep.insert("seed", 1);
  sweep.insert("set", toml::table{{"stop", toml::table{{"duration", duration}}}});
  toml::array params;
  params.push_back(toml::table{{"key", "plant.friction"}, {"dist", "uniform"}, {"low", 0.99}, {"high", 1.01}});
  sweep.insert("montecarlo", toml::table{{"count", runs}, {"param", params}});
  return parseSweep(sweep, "(bench sweep-scale sweep)");
}

}  // namespace

SweepScaleTiming benchSweepScale(const std::string& scenario_path, const std::vector<int64_t>& run_counts,
                                 double duration, int jobs) {
  if (run_counts.size() != 2 || run_counts[0] < 1 || run_counts[1] <= run_counts[0] || run_counts[1] > 1000000)
    throw std::invalid_argument(fmt::format(
        "bench: sweep-scale run counts = {} must be two ascending counts in [1, 1000000]",
        fmt::join(run_counts, ", ")));
  const fs::path scratch =
      fs::temp_directory_path() / ("fivelink-bench-sweep-scale-" + std::to_string(::getpid()));
  SweepScaleTiming out;
  out.duration_s = duration;
  out.peak_reset = true;
  std::mutex run_cpu_mutex;
  for (const int64_t runs : run_counts) {
    const SweepSpec spec = scaleSweep(scenario_path, runs, duration);
    double run_cpu = 0.0;
    SweepOptions o;
    o.jobs = jobs;
    o.progress = false;
    o.keep_rows = false;
    o.out_dir = (scratch / std::to_string(runs)).string();
    o.run = [&](const Scenario& s, const RunOptions& ro) {
      const double t0 = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
      RunResult r = runScenario(s, ro);
      const double dt = cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - t0;
      std::lock_guard<std::mutex> lock(run_cpu_mutex);
      run_cpu += dt;
      return r;
    };
    out.peak_reset = resetPeakRss() && out.peak_reset;
    const double c0 = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
    const SweepOutcome r = runSweep(spec, o);
    SweepScalePoint p;
    p.cpu_s = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - c0;
    p.peak_rss_mb = statusKb("VmHWM") / 1024.0;
    p.runs = r.runs;
    p.wall_s = r.wall_s;
    p.run_cpu_s = run_cpu;
    out.jobs = r.jobs;
    out.metric_columns = static_cast<int>(r.summary["metrics"].size());
    out.points.push_back(p);
    std::error_code ec;
    fs::remove_all(o.out_dir, ec);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  const SweepScalePoint& small = out.points[0];
  const SweepScalePoint& big = out.points[1];
  out.overhead_us_per_run = 1e6 * (big.cpu_s - big.run_cpu_s) / static_cast<double>(big.runs);
  out.rss_ratio = small.peak_rss_mb > 0 ? big.peak_rss_mb / small.peak_rss_mb : 0.0;
  out.bytes_per_extra_run =
      (big.peak_rss_mb - small.peak_rss_mb) * 1024.0 * 1024.0 / static_cast<double>(big.runs - small.runs);
  out.percentile_bytes_per_run = 8.0 * out.metric_columns;
  return out;
}

nlohmann::json SweepScaleTiming::toJson() const {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points)
    pts.push_back({{"runs", p.runs},
                   {"wall_s", p.wall_s},
                   {"cpu_s", p.cpu_s},
                   {"run_cpu_s", p.run_cpu_s},
                   {"peak_rss_mb", p.peak_rss_mb}});
  return {{"jobs", jobs},
          {"duration_s", duration_s},
          {"points", pts},
          {"peak_reset", peak_reset},
          {"metric_columns", metric_columns},
          {"overhead_us_per_run", overhead_us_per_run},
          {"overhead_mj_steps", overhead_mj_steps},
          {"rss_ratio", rss_ratio},
          {"bytes_per_extra_run", bytes_per_extra_run},
          {"percentile_bytes_per_run", percentile_bytes_per_run}};
}

}  // namespace fivelink::harness
