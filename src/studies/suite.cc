// The main job (studies/suite.h): the scenario runs, the ground-force
// comparisons, the long sweeps, the maps and the Poincaré domain, the gait
// front, the timestep frontier, the leaderboard of robustness cards, then
// the table, suite.json and the report.
#include "studies/suite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "card/leaderboard.h"
#include "common/data_paths.h"
#include "common/toml_files.h"
#include "harness/output/output_files.h"
#include "harness/output/plot_script.h"
#include "harness/run/runner.h"
#include "harness/sweep/sweep.h"
#include "harness/sweep/sweep_spec.h"
#include "studies/gait_front.h"
#include "studies/poincare_domain.h"
#include "studies/robustness_map.h"
#include "studies/timestep_frontier.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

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

/// What the sections add to: the table rows (suite.json), the printed
/// table and the time per section.
struct SuiteTable {
  nlohmann::json rows = nlohmann::json::array();
  std::string text;
  std::string timing = "\ntime per section\n";
  int errors = 0;                          ///< runs that ended in an error
  std::map<std::string, size_t> row_of;    ///< scenario name -> row
};

/// Every file parsed first, so that a bad file stops the main job before
/// anything runs; the ones with `suite = true`.
std::vector<Scenario> loadSuiteScenarios(const std::vector<fs::path>& files) {
  std::vector<Scenario> suite;
  for (const fs::path& f : files) {
    Scenario s = loadScenario(f.string());
    if (s.suite) suite.push_back(std::move(s));
  }
  return suite;
}

/// The (run, record.compare_with) pairs; a record.compare_with naming no
/// other suite scenario throws before anything runs.
std::vector<std::pair<std::string, std::string>> suiteComparisons(const std::vector<Scenario>& suite) {
  std::string names;
  for (const auto& s : suite) names += (names.empty() ? "" : ", ") + s.name;
  std::vector<std::pair<std::string, std::string>> compares;
  for (const auto& s : suite) {
    if (s.record.compare_with.empty()) continue;
    const bool known = std::any_of(suite.begin(), suite.end(),
                                   [&](const auto& o) { return o.name == s.record.compare_with; });
    if (!known || s.record.compare_with == s.name)
      throw ScenarioError(fmt::format("{} = \"{}\" must name another suite scenario: {}",
                                      s.record.compare_with_where, s.record.compare_with, names));
    compares.emplace_back(s.name, s.record.compare_with);
  }
  return compares;
}

/// One run per suite scenario into OUT/<name>, a table row each.
void runSuiteScenarios(const std::vector<Scenario>& suite, const SuiteOptions& o, Clock::time_point t_scenarios,
                       SuiteTable& t) {
  double renders_s = 0.0, plots_s = 0.0;  // of the scenario runs
  for (const Scenario& s : suite) {
    if (!o.quiet) std::fprintf(stderr, "suite: running %s ...\n", s.name.c_str());
    RunOptions opt;
    opt.out_dir = (fs::path(o.out) / s.name).string();
    opt.render = !o.no_render;
    opt.quiet = o.quiet;
    const RunResult r = runScenario(s, opt);
    if (!r.error.empty()) ++t.errors;
    renders_s += r.wall.renders;
    plots_s += r.wall.plots;
    const std::string note = !r.error.empty() ? r.error : r.fall_detail;
    t.text += fmt::format("{:<34} {:>10} {:>9.3f} {:>6} {:>8.1f}  {}\n", s.name, toString(r.status),
                          r.duration_s, r.steps, r.wall.total(), note);
    nlohmann::json row = r.summary();
    row["out_dir"] = opt.out_dir;
    t.row_of[s.name] = t.rows.size();
    t.rows.push_back(row);
  }
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "scenarios (runs, outputs, replays)",
                          seconds(t_scenarios) - renders_s - plots_s);
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "renders (frames, stick diagrams)", renders_s);
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "plots", plots_s);
}

/// Ground forces of a run next to another's (seed 002 Fig. 12: compliant vs
/// rigid): the numbers in its row, the comparison plot in its folder.
void runGroundForceComparisons(const std::vector<std::pair<std::string, std::string>>& compares,
                               const SuiteOptions& o, SuiteTable& t) {
  const auto t_compare = Clock::now();
  for (const auto& [name, other] : compares) {
    nlohmann::json& row = t.rows[t.row_of[name]];
    row["grf_vs"] = groundForceComparison(row, t.rows[t.row_of[other]], other);
    const int rc = runPlotScript(row["out_dir"].get<std::string>(), o.quiet, defaultPlotScript(),
                                 {"--compare", t.rows[t.row_of[other]]["out_dir"].get<std::string>()});
    if (rc != 0) row["grf_vs"]["plot_error"] = fmt::format("scripts/plots.py exited with {}", rc);
    t.text += fmt::format("{:<34} GRF vs {}: {}\n", name, other, row["grf_vs"]["text"].get<std::string>());
  }
  if (!compares.empty())
    t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "ground-force comparisons", seconds(t_compare));
}

/// The long sweeps of the main job: every SCENARIOS/suite_sweeps/*.toml
/// into OUT/sweeps/<name>.
void runSuiteSweeps(const SuiteOptions& o, SuiteTable& t) {
  const fs::path sweep_dir = fs::path(o.scenarios) / "suite_sweeps";
  std::vector<fs::path> sweeps;
  if (fs::is_directory(sweep_dir)) sweeps = common::tomlFilesIn(sweep_dir);
  if (sweeps.empty() || o.no_sweeps) return;
  t.text += fmt::format("\n{:<34} {:>6} {:>9} {:>6} {:>8} {:>6} {:>8} {:>9} {:>8}  {}\n", "sweep", "runs",
                        "completed", "fell", "diverged", "error", "settled", "survival", "wall [s]", "results");
  for (const fs::path& f : sweeps) {
    const SweepSpec spec = loadSweep(f.string());
    if (!o.quiet) std::fprintf(stderr, "suite: sweep %s ...\n", spec.name.c_str());
    SweepOptions so;
    so.out_dir = (fs::path(o.out) / "sweeps" / spec.name).string();
    so.jobs = o.jobs;
    so.progress = !o.quiet;
    so.replace = true;  // the main job rewrites its own folder, whatever sweep it held
    const SweepOutcome out = runSweep(spec, so);
    const nlohmann::json& sm = out.summary;
    auto count = [&](const char* k) { return sm["status_counts"].value(k, 0); };
    const std::string settled =
        sm["completed_settled"].is_number() ? fmt::format("{}", sm["completed_settled"].get<long>()) : "-";
    t.text += fmt::format("{:<34} {:>6} {:>9} {:>6} {:>8} {:>6} {:>8} {:>9.3f} {:>8.1f}  {}\n", spec.name,
                          sm["runs"].get<long>(), count("completed"), count("fell"), count("diverged"),
                          count("error"), settled, sm["survival_rate"].get<double>(), out.wall_s,
                          so.out_dir + "/results.csv");
    t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "sweep " + spec.name, out.wall_s);
    nlohmann::json row = sm;
    row["out_dir"] = so.out_dir;
    row["wall_s"] = out.wall_s;
    t.rows.push_back(row);
  }
}

/// Robustness maps (SCENARIOS/suite_maps/*.toml) and the Poincaré domain
/// against the engine, into OUT/maps/ (studies/robustness_map.h,
/// poincare_domain.h). A scenario folder without suite_maps/ (a small suite
/// of the tests) skips both.
void runSuiteMaps(const SuiteOptions& o, SuiteTable& t) {
  const fs::path map_dir = fs::path(o.scenarios) / "suite_maps";
  if (o.no_sweeps || o.no_maps || !fs::is_directory(map_dir)) return;
  const std::vector<fs::path> maps = common::tomlFilesIn(map_dir);
  const std::string maps_out = (fs::path(o.out) / "maps").string();
  ensureDirectory(maps_out);
  if (!maps.empty()) t.text += "\n" + mapTableHeader();
  for (const fs::path& f : maps) {
    const MapSpec spec = loadMap(f.string());
    if (!o.quiet) std::fprintf(stderr, "suite: map %s ...\n", spec.sweep.name.c_str());
    MapOptions mo;
    mo.out_dir = maps_out;
    mo.jobs = o.jobs;
    mo.progress = !o.quiet;
    const MapOutcome m = runMap(spec, mo);
    t.text += m.text;
    t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "map " + spec.sweep.name, m.wall_s);
    t.rows.push_back({{"name", spec.sweep.name}, {"kind", "map"}, {"out_dir", m.map["sweep_dir"]},
                      {"png", m.png}, {"survival_rate", m.map["survival_rate"]}, {"runs", m.map["runs"]},
                      {"wall_s", m.wall_s}});
  }
  if (!o.quiet) std::fprintf(stderr, "suite: Poincare domain ...\n");
  DomainOptions dopt;
  dopt.jobs = o.jobs;
  dopt.out_dir = maps_out;
  const DomainReport dom = runPoincareDomain(dopt);
  t.text += dom.text;
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "Poincare domain", dom.wall_s);
  t.rows.push_back({{"name", "poincare_domain"}, {"kind", "domain"}, {"out_dir", maps_out},
                    {"runs", dom.runs}, {"wall_s", dom.wall_s}});
}

/// Seed 002's convergence claim over the designed gaits (studies/gait_front.h),
/// into OUT/gait_front.
void runSuiteGaitFront(const SuiteOptions& o, SuiteTable& t) {
  FrontOptions fo;
  fo.out_dir = (fs::path(o.out) / "gait_front").string();
  fo.jobs = o.jobs;
  fo.quiet = o.quiet;
  const FrontOutcome fr = runGaitFront(fo);
  t.text += "\n" + fr.text;
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "gait front", fr.wall_s);
  t.rows.push_back({{"name", "gait_front"}, {"out_dir", fo.out_dir}, {"answer", fr.front["answer"]},
                    {"wall_s", fr.wall_s}});
}

/// The engine-timestep speed-accuracy frontier (docs/results/performance.md)
/// into OUT/timestep_frontier.json.
void runSuiteTimestepFrontier(const SuiteOptions& o, SuiteTable& t) {
  if (!o.quiet) std::fprintf(stderr, "suite: timestep frontier ...\n");
  const FrontierReport frontier =
      runTimestepFrontier(defaultFrontierCases(), defaultFrontierTimesteps(), o.jobs, /*max_steps=*/15);
  writeJsonAtomic((fs::path(o.out) / "timestep_frontier.json").string(), frontier.toJson());
  t.text += frontier.text();
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "timestep frontier", frontier.wall_s);
}

/// The leaderboard entries of the main job: the default ones
/// (card::defaultLeaderboardEntries) and HZD on dehghani and rabbit, each
/// scored on its own undisturbed walk (scenarios/*_hzd.toml), every card of
/// the card's own 30 steps (docs/card.md "Leaderboard": 20 steps changed
/// the thresholds, not only the time).
std::vector<card::LeaderboardEntry> suiteLeaderboardEntries() {
  std::vector<card::LeaderboardEntry> entries = card::defaultLeaderboardEntries();
  // HZD next to law (40): the walking rows, before the double-support row.
  const auto dsp = std::find_if(entries.begin(), entries.end(),
                                [](const card::LeaderboardEntry& e) { return e.group != "walking"; });
  const std::vector<card::LeaderboardEntry> hzd = {
      {"hzd", "dehghani", "scenarios/dehghani_hzd.toml", "", {}, {}, {}},
      {"hzd", "rabbit", "scenarios/rabbit_hzd.toml", "", {}, {}, {}},
  };
  entries.insert(dsp, hzd.begin(), hzd.end());
  return entries;
}

/// The robustness cards of every controller-robot entry and their
/// leaderboard (docs/card.md) into OUT/cards: leaderboard.json,
/// leaderboard.md and one card folder each.
void runSuiteCards(const SuiteOptions& o, SuiteTable& t) {
  if (!o.quiet) std::fprintf(stderr, "suite: robustness cards ...\n");
  const auto t0 = Clock::now();
  card::LeaderboardOptions lo;
  lo.entries = suiteLeaderboardEntries();
  lo.out_dir = (fs::path(o.out) / "cards").string();
  lo.jobs = o.jobs;
  const nlohmann::json lb = card::runLeaderboard(lo);
  const double wall_s = seconds(t0);
  t.text += "\nleaderboard (" + lo.out_dir + "/leaderboard.md)\n" + card::leaderboardMarkdown(lb);
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "robustness cards", wall_s);
  t.rows.push_back({{"name", "leaderboard"}, {"kind", "cards"}, {"out_dir", lo.out_dir},
                    {"rows", lb["rows"].size()}, {"wall_s", wall_s}});
}

/// suite.json, suite.txt and the printed table, then the report a person
/// reads: OUT/index.html (scripts/report.py) and its path. 1 when the
/// report fails.
int writeSuiteReport(const SuiteOptions& o, Clock::time_point t_scenarios, SuiteTable& t) {
  t.timing += fmt::format("  {:<40} {:>8.1f} s\n", "total", seconds(t_scenarios));
  t.text += t.timing;
  writeJsonAtomic((fs::path(o.out) / "suite.json").string(), t.rows);
  writeFileAtomic((fs::path(o.out) / "suite.txt").string(), t.text);
  std::cout << t.text << std::flush;
  const int report_rc = runPlotScript(o.out, false, common::dataPath("scripts/report.py"));
  if (report_rc != 0) {
    std::fprintf(stderr, "suite: scripts/report.py exited with %d, no %s/index.html\n", report_rc, o.out.c_str());
    return 1;
  }
  // Falls and divergences are results of the suite (the table says which);
  // only bad input (an exception) makes the main job fail.
  if (t.errors && !o.quiet) std::fprintf(stderr, "suite: %d run(s) diverged, see the table\n", t.errors);
  return 0;
}

}  // namespace

int runSuite(SuiteOptions o) {
  if (o.scenarios.empty()) o.scenarios = common::dataPath("scenarios").string();
  const std::vector<fs::path> files = common::tomlFilesIn(o.scenarios);
  ensureDirectory(o.out);
  SuiteTable t;
  t.text = fmt::format("{:<34} {:>10} {:>9} {:>6} {:>8}  {}\n", "scenario", "status", "sim [s]", "steps",
                       "wall [s]", "note");
  const std::vector<Scenario> suite = loadSuiteScenarios(files);
  const auto compares = suiteComparisons(suite);
  const auto t_scenarios = Clock::now();
  runSuiteScenarios(suite, o, t_scenarios, t);
  runGroundForceComparisons(compares, o, t);
  runSuiteSweeps(o, t);
  runSuiteMaps(o, t);
  if (!o.no_front) runSuiteGaitFront(o, t);
  if (!o.no_sweeps) runSuiteTimestepFrontier(o, t);
  if (!o.no_cards) runSuiteCards(o, t);
  return writeSuiteReport(o, t_scenarios, t);
}

}  // namespace fivelink::harness
