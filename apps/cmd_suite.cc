// `fivelink suite [--out DIR] [--scenarios DIR] [--no-render]`: the main job.
// Runs every scenarios/*.toml with `suite = true`, writes each run's folder
// (with renders) under DIR, prints one results table, writes DIR/suite.json,
// then the report DIR/index.html (scripts/report.py) and prints its path.
// Exit code 1 when the report fails; falls and divergences are results, and
// each scenario may say whether it is expected to fall.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "command_registry.h"
#include "common/data_paths.h"
#include "harness/gait_front.h"
#include "harness/output_files.h"
#include "harness/poincare_domain.h"
#include "harness/robustness_map.h"
#include "harness/runner.h"
#include "harness/sweep.h"
#include "harness/sweep_spec.h"
#include "harness/timestep_frontier.h"
#include "render/plot_script.h"

namespace fs = std::filesystem;

namespace {

/// Means over the walked steps of per_step[key]; NaN without steps.
double stepMean(const nlohmann::json& summary, const char* key) {
  const nlohmann::json* steps = summary.contains("metrics") && summary["metrics"].contains("per_step")
                                    ? &summary["metrics"]["per_step"]
                                    : nullptr;
  if (!steps || steps->empty()) return std::nan("");
  double sum = 0.0;
  for (const auto& st : *steps) sum += st.value(key, 0.0);
  return sum / static_cast<double>(steps->size());
}

/// The numbers behind seed 002 Fig. 12: per-step means of the touchdown force
/// peak, the stance-foot slip and the friction ratio of `run` next to `other`
/// (e.g. the rigid run).
nlohmann::json groundForceComparison(const nlohmann::json& run, const nlohmann::json& other,
                                     const std::string& other_name) {
  nlohmann::json c;
  c["other"] = other_name;
  c["peak_normal_force_mean_N"] = stepMean(run, "peak_normal_force");
  c["other_peak_normal_force_mean_N"] = stepMean(other, "peak_normal_force");
  c["stance_slip_mean_mm"] = stepMean(run, "stance_slip_mm");
  c["other_stance_slip_mean_mm"] = stepMean(other, "stance_slip_mm");
  c["max_friction_ratio_mean"] = stepMean(run, "max_friction_ratio");
  c["other_max_friction_ratio_mean"] = stepMean(other, "max_friction_ratio");
  c["text"] = fmt::format("touchdown peak Fn {:.0f} N vs {:.0f} N, slip {:.1f} vs {:.1f} mm per step",
                          c["peak_normal_force_mean_N"].get<double>(),
                          c["other_peak_normal_force_mean_N"].get<double>(),
                          c["stance_slip_mean_mm"].get<double>(), c["other_stance_slip_mean_mm"].get<double>());
  return c;
}

struct SuiteArgs {
  std::string out = "renders";
  std::string scenarios;  ///< default: <data root>/scenarios
  bool no_render = false, quiet = false, no_sweeps = false, no_front = false, no_maps = false;
  int jobs = 2;
};

std::function<int()> setupSuite(CLI::App& app) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* sub = app.add_subcommand("suite", "Run the default scenario suite (the main job)");
  sub->add_option("--out", args->out, "Output directory (default renders/)");
  sub->add_option("--scenarios", args->scenarios, "Scenario directory (default: the data folder's scenarios/)")->check(CLI::ExistingDirectory);
  sub->add_flag("--no-render", args->no_render, "Skip frames and stick diagrams");
  sub->add_flag("--quiet", args->quiet, "Only the final table");
  sub->add_flag("--no-sweeps", args->no_sweeps, "Skip scenarios/suite_sweeps/*.toml");
  sub->add_flag("--no-maps", args->no_maps, "Skip the robustness maps (scenarios/suite_maps/*.toml) and the Poincare domain");
  sub->add_flag("--no-front", args->no_front, "Skip the gait front (DIR/gait_front/front.json)");
  sub->add_option("--jobs", args->jobs, "Worker threads for the sweeps")->check(CLI::Range(1, 256));
  return [args]() {
    if (args->scenarios.empty()) args->scenarios = fivelink::common::dataPath("scenarios").string();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(args->scenarios))
      if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    fivelink::harness::ensureDirectory(args->out);
    nlohmann::json table = nlohmann::json::array();
    int errors = 0;
    using Clock = std::chrono::steady_clock;
    auto seconds = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    std::string text = fmt::format("{:<34} {:>10} {:>9} {:>6} {:>8}  {}\n", "scenario", "status",
                                   "sim [s]", "steps", "wall [s]", "note");
    std::string timing = "\ntime per section\n";
    // Parse every suite scenario first: a bad file or a record.compare_with
    // naming no suite scenario stops the main job before anything runs.
    std::vector<fivelink::harness::Scenario> suite;
    for (const fs::path& f : files) {
      fivelink::harness::Scenario s = fivelink::harness::loadScenario(f.string());
      if (s.suite) suite.push_back(std::move(s));
    }
    std::string names;
    for (const auto& s : suite) names += (names.empty() ? "" : ", ") + s.name;
    std::map<std::string, size_t> row_of;                      // scenario name -> table row
    std::vector<std::pair<std::string, std::string>> compares;  // (run, record.compare_with)
    for (const auto& s : suite) {
      if (s.record.compare_with.empty()) continue;
      const bool known = std::any_of(suite.begin(), suite.end(),
                                     [&](const auto& o) { return o.name == s.record.compare_with; });
      if (!known || s.record.compare_with == s.name)
        throw fivelink::harness::ScenarioError(fmt::format(
            "{} = \"{}\" must name another suite scenario: {}", s.record.compare_with_where,
            s.record.compare_with, names));
      compares.emplace_back(s.name, s.record.compare_with);
    }
    const auto t_scenarios = Clock::now();
    double renders_s = 0.0, plots_s = 0.0;  // of the scenario runs
    for (const fivelink::harness::Scenario& s : suite) {
      if (!args->quiet) std::fprintf(stderr, "suite: running %s ...\n", s.name.c_str());
      fivelink::harness::RunOptions opt;
      opt.out_dir = (fs::path(args->out) / s.name).string();
      opt.render = !args->no_render;
      opt.quiet = args->quiet;
      const fivelink::harness::RunResult r = fivelink::harness::runScenario(s, opt);
      if (!r.error.empty()) ++errors;
      renders_s += r.wall.renders;
      plots_s += r.wall.plots;
      const std::string note = !r.error.empty() ? r.error : r.fall_detail;
      text += fmt::format("{:<34} {:>10} {:>9.3f} {:>6} {:>8.1f}  {}\n", s.name, toString(r.status),
                          r.duration_s, r.steps, r.wall.total(), note);
      nlohmann::json row = r.summary();
      row["out_dir"] = opt.out_dir;
      row_of[s.name] = table.size();
      table.push_back(row);
    }
    timing += fmt::format("  {:<40} {:>8.1f} s\n", "scenarios (runs, outputs, replays)",
                          seconds(t_scenarios) - renders_s - plots_s);
    timing += fmt::format("  {:<40} {:>8.1f} s\n", "renders (frames, stick diagrams)", renders_s);
    timing += fmt::format("  {:<40} {:>8.1f} s\n", "plots", plots_s);
    // Ground forces of a run next to another's (seed 002 Fig. 12: compliant vs rigid).
    const auto t_compare = Clock::now();
    for (const auto& [name, other] : compares) {
      nlohmann::json& row = table[row_of[name]];
      row["grf_vs"] = groundForceComparison(row, table[row_of[other]], other);
      const int rc = fivelink::render::runPlotScript(
          row["out_dir"].get<std::string>(), args->quiet, fivelink::render::defaultPlotScript(),
          {"--compare", table[row_of[other]]["out_dir"].get<std::string>()});
      if (rc != 0) row["grf_vs"]["plot_error"] = fmt::format("scripts/plots.py exited with {}", rc);
      text += fmt::format("{:<34} GRF vs {}: {}\n", name, other, row["grf_vs"]["text"].get<std::string>());
    }
    if (!compares.empty()) timing += fmt::format("  {:<40} {:>8.1f} s\n", "ground-force comparisons", seconds(t_compare));
    // The long sweeps of the main job: every scenarios/suite_sweeps/*.toml.
    const fs::path sweep_dir = fs::path(args->scenarios) / "suite_sweeps";
    std::vector<fs::path> sweeps;
    if (fs::is_directory(sweep_dir))
      for (const auto& e : fs::directory_iterator(sweep_dir))
        if (e.is_regular_file() && e.path().extension() == ".toml") sweeps.push_back(e.path());
    std::sort(sweeps.begin(), sweeps.end());
    if (!sweeps.empty() && !args->no_sweeps) {
      text += fmt::format("\n{:<34} {:>6} {:>9} {:>6} {:>8} {:>6} {:>8} {:>9} {:>8}  {}\n", "sweep", "runs",
                          "completed", "fell", "diverged", "error", "settled", "survival", "wall [s]", "results");
      for (const fs::path& f : sweeps) {
        const fivelink::harness::SweepSpec spec = fivelink::harness::loadSweep(f.string());
        if (!args->quiet) std::fprintf(stderr, "suite: sweep %s ...\n", spec.name.c_str());
        fivelink::harness::SweepOptions so;
        so.out_dir = (fs::path(args->out) / "sweeps" / spec.name).string();
        so.jobs = args->jobs;
        so.progress = !args->quiet;
        so.replace = true;  // the main job rewrites its own folder, whatever sweep it held
        const fivelink::harness::SweepOutcome out = fivelink::harness::runSweep(spec, so);
        const nlohmann::json& sm = out.summary;
        auto count = [&](const char* k) { return sm["status_counts"].value(k, 0); };
        const std::string settled = sm["completed_settled"].is_number() ? fmt::format("{}", sm["completed_settled"].get<long>()) : "-";
        text += fmt::format("{:<34} {:>6} {:>9} {:>6} {:>8} {:>6} {:>8} {:>9.3f} {:>8.1f}  {}\n", spec.name,
                            sm["runs"].get<long>(), count("completed"), count("fell"), count("diverged"), count("error"),
                            settled, sm["survival_rate"].get<double>(), out.wall_s, so.out_dir + "/results.csv");
        timing += fmt::format("  {:<40} {:>8.1f} s\n", "sweep " + spec.name, out.wall_s);
        nlohmann::json row = sm;
        row["out_dir"] = so.out_dir;
        row["wall_s"] = out.wall_s;
        table.push_back(row);
      }
    }
    // Robustness maps (scenarios/suite_maps/*.toml) and the Poincaré domain
    // against the engine: DIR/maps/ (harness/robustness_map.h, poincare_domain.h).
    // A scenario folder without suite_maps/ (a small suite of the tests) skips both.
    const fs::path map_dir = fs::path(args->scenarios) / "suite_maps";
    if (!args->no_sweeps && !args->no_maps && fs::is_directory(map_dir)) {
      std::vector<fs::path> maps;
      for (const auto& e : fs::directory_iterator(map_dir))
        if (e.is_regular_file() && e.path().extension() == ".toml") maps.push_back(e.path());
      std::sort(maps.begin(), maps.end());
      const std::string maps_out = (fs::path(args->out) / "maps").string();
      fivelink::harness::ensureDirectory(maps_out);
      if (!maps.empty()) text += "\n" + fivelink::harness::mapTableHeader();
      for (const fs::path& f : maps) {
        const fivelink::harness::MapSpec spec = fivelink::harness::loadMap(f.string());
        if (!args->quiet) std::fprintf(stderr, "suite: map %s ...\n", spec.sweep.name.c_str());
        fivelink::harness::MapOptions mo;
        mo.out_dir = maps_out;
        mo.jobs = args->jobs;
        mo.progress = !args->quiet;
        const fivelink::harness::MapOutcome m = fivelink::harness::runMap(spec, mo);
        text += m.text;
        timing += fmt::format("  {:<40} {:>8.1f} s\n", "map " + spec.sweep.name, m.wall_s);
        table.push_back({{"name", spec.sweep.name}, {"kind", "map"}, {"out_dir", m.map["sweep_dir"]},
                         {"png", m.png}, {"survival_rate", m.map["survival_rate"]}, {"runs", m.map["runs"]},
                         {"wall_s", m.wall_s}});
      }
      if (!args->quiet) std::fprintf(stderr, "suite: Poincare domain ...\n");
      fivelink::harness::DomainOptions dopt;
      dopt.jobs = args->jobs;
      dopt.out_dir = maps_out;
      const fivelink::harness::DomainReport dom = fivelink::harness::runPoincareDomain(dopt);
      text += dom.text;
      timing += fmt::format("  {:<40} {:>8.1f} s\n", "Poincare domain", dom.wall_s);
      table.push_back({{"name", "poincare_domain"}, {"kind", "domain"}, {"out_dir", maps_out},
                       {"runs", dom.runs}, {"wall_s", dom.wall_s}});
    }
    if (!args->no_front) {  // seed 002's convergence claim: harness/gait_front.h
      fivelink::harness::FrontOptions fo;
      fo.out_dir = (fs::path(args->out) / "gait_front").string();
      fo.jobs = args->jobs;
      fo.quiet = args->quiet;
      const fivelink::harness::FrontOutcome fr = fivelink::harness::runGaitFront(fo);
      text += "\n" + fr.text;
      timing += fmt::format("  {:<40} {:>8.1f} s\n", "gait front", fr.wall_s);
      table.push_back({{"name", "gait_front"}, {"out_dir", fo.out_dir}, {"answer", fr.front["answer"]}, {"wall_s", fr.wall_s}});
    }
    if (!args->no_sweeps) {
      // The engine-timestep speed-accuracy frontier (docs/results/performance.md).
      if (!args->quiet) std::fprintf(stderr, "suite: timestep frontier ...\n");
      const fivelink::harness::FrontierReport frontier = fivelink::harness::runTimestepFrontier(
          fivelink::harness::defaultFrontierCases(), fivelink::harness::defaultFrontierTimesteps(), args->jobs,
          /*max_steps=*/15);
      fivelink::harness::writeJsonAtomic((fs::path(args->out) / "timestep_frontier.json").string(),
                                         frontier.toJson());
      text += frontier.text();
      timing += fmt::format("  {:<40} {:>8.1f} s\n", "timestep frontier", frontier.wall_s);
    }
    timing += fmt::format("  {:<40} {:>8.1f} s\n", "total", seconds(t_scenarios));
    text += timing;
    fivelink::harness::writeJsonAtomic((fs::path(args->out) / "suite.json").string(), table);
    fivelink::harness::writeFileAtomic((fs::path(args->out) / "suite.txt").string(), text);
    std::cout << text << std::flush;
    // The report a person reads: DIR/index.html (scripts/report.py), then its path.
    const int report_rc = fivelink::render::runPlotScript(args->out, false,
                                                          fivelink::common::dataPath("scripts/report.py"));
    if (report_rc != 0) {
      std::fprintf(stderr, "suite: scripts/report.py exited with %d, no %s/index.html\n", report_rc,
                   args->out.c_str());
      return 1;
    }
    // Falls and divergences are results of the suite (the table says which);
    // only bad input (an exception) makes the main job fail.
    if (errors && !args->quiet) std::fprintf(stderr, "suite: %d run(s) diverged, see the table\n", errors);
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("suite", setupSuite);
