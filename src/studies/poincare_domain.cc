#include "studies/poincare_domain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/parallel_for.h"
#include "gait/timescale/gait_analysis.h"
#include "gait/gait_file.h"
#include "gait/gait_robot.h"
#include "harness/config/file_paths.h"
#include "harness/config/scenario.h"
#include "harness/output/output_files.h"
#include "harness/output/plot_script.h"
#include "harness/run/runner.h"
#include "harness/sweep/sweep_spec.h"
#include "model/five_link_model.h"
#include "model/params.h"

namespace fivelink::harness {
namespace fs = std::filesystem;

namespace {

struct Point {
  size_t ground = 0;
  double k = 1.0;
};

struct Eval {
  bool survived = false;
  nlohmann::json run;
};

/// Evaluates every point on `jobs` threads (each run builds its own plant).
std::vector<Eval> evaluate(const std::vector<Point>& points, const std::vector<toml::table>& bases,
                           const std::vector<std::string>& sources, int jobs) {
  std::vector<Eval> out(points.size());
  common::parallelFor(jobs, points.size(), [&](size_t i) {
    toml::table t = bases[points[i].ground];
    setValue(t, "initial.zeta_scale", points[i].k);
    const Scenario s = parseScenario(t, sources[points[i].ground]);
    RunOptions o;
    o.quiet = true;
    const RunResult r = runScenario(s, o);
    Eval e;
    e.survived = r.status == RunStatus::kCompleted;
    e.run = {{"zeta_scale", points[i].k},
             {"status", toString(r.status)},
             {"steps", r.steps},
             {"duration_s", r.duration_s},
             {"fall_category", r.fall_category == FallCategory::kNone ? "" : toString(r.fall_category)},
             {"fall_detail", r.fall_detail},
             {"mu", r.metrics.value("mu", nlohmann::json())},
             {"max_friction_ratio", r.metrics.value("max_friction_ratio", nlohmann::json())},
             {"zeta0", r.metrics.value("zeta0", nlohmann::json::array())}};
    out[i] = std::move(e);
  });
  return out;
}

double rounded(double k) { return std::round(k * 1e6) / 1e6; }

}  // namespace

std::vector<DomainGround> defaultDomainGrounds() {
  return {{"rigid", "scenarios/dehghani_nominal.toml"},
          {"soft", "scenarios/dehghani_soft_native.toml"},
          {"hunt_crossley", "scenarios/dehghani_hunt_crossley.toml"}};
}

DomainReport runPoincareDomain(const DomainOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<toml::table> bases;
  std::vector<std::string> sources;
  std::string gait_file;
  for (const DomainGround& g : opt.grounds) {
    const std::string path = common::dataPath(g.scenario).string();
    toml::table t = readToml(path);
    setValue(t, "suite", false);
    setValue(t, "stop.max_steps", static_cast<int64_t>(opt.max_steps));
    setValue(t, "controller.options.analytic_steps", static_cast<int64_t>(0));
    const Scenario s = parseScenario(t, path);
    if (gait_file.empty() && !s.initial.gait.empty()) {
      const FileLookup f = findFile(s.initial.gait, path);
      if (!f.found()) throw ScenarioError(path + ": initial.gait not found: " + f.triedList());
      gait_file = f.path;
    }
    bases.push_back(std::move(t));
    sources.push_back(path);
  }
  // The prediction of the gait's Poincaré map, at the gait's friction
  // coefficient μ (the one it was designed for; eq. 31's friction bounds).
  auto predict = [&](std::optional<double> mu) {
    const gait::GaitFile g = gait::loadGaitFile(gait_file);
    const model::FiveLinkModel m(
        gait::loadGaitRobot(g, gait_file, "set plant.robot of the domain's scenarios to the gait's robot").params);
    gait::AnalysisOptions ao;
    ao.mu = mu.value_or(g.mu);
    const gait::GaitAnalysis a = gait::analyzeGait(m, g.trajectory, ao, g.stance);
    return nlohmann::json{{"gait", gait_file},
                          {"mu", ao.mu},
                          {"eta_star", a.eta_star},
                          {"eta_lo", a.domain_lo},
                          {"eta_hi", a.domain_hi},
                          {"zeta0_star", a.zeta0_star},
                          {"zeta_scale_lo", std::sqrt(a.domain_lo / a.eta_star)},
                          {"zeta_scale_hi", std::sqrt(a.domain_hi / a.eta_star)}};
  };
  nlohmann::json predicted;
  if (!gait_file.empty()) predicted = predict(std::nullopt);
  // Coarse scan.
  std::vector<double> coarse;
  for (int i = 0;; ++i) {
    const double k = rounded(opt.lo + i * opt.coarse);
    if (k > opt.hi + 1e-9) break;
    coarse.push_back(k);
  }
  std::vector<Point> points;
  for (size_t g = 0; g < opt.grounds.size(); ++g)
    for (double k : coarse) points.push_back({g, k});
  std::vector<Eval> evals = evaluate(points, bases, sources, opt.jobs);
  std::vector<std::vector<std::pair<double, Eval>>> seen(opt.grounds.size());
  for (size_t i = 0; i < points.size(); ++i) seen[points[i].ground].emplace_back(points[i].k, evals[i]);
  // Bisect every transition of the coarse scan.
  struct Bracket {
    size_t ground;
    double a, b;
    bool survived_a;
  };
  std::vector<Bracket> brackets;
  for (size_t g = 0; g < seen.size(); ++g)
    for (size_t i = 0; i + 1 < seen[g].size(); ++i)
      if (seen[g][i].second.survived != seen[g][i + 1].second.survived)
        brackets.push_back({g, seen[g][i].first, seen[g][i + 1].first, seen[g][i].second.survived});
  for (;;) {
    std::vector<size_t> open;
    points.clear();
    for (size_t i = 0; i < brackets.size(); ++i)
      if (brackets[i].b - brackets[i].a > opt.resolution + 1e-9) {
        open.push_back(i);
        points.push_back({brackets[i].ground, rounded(0.5 * (brackets[i].a + brackets[i].b))});
      }
    if (open.empty()) break;
    evals = evaluate(points, bases, sources, opt.jobs);
    for (size_t j = 0; j < open.size(); ++j) {
      Bracket& br = brackets[open[j]];
      seen[br.ground].emplace_back(points[j].k, evals[j]);
      (evals[j].survived == br.survived_a ? br.a : br.b) = points[j].k;
    }
  }
  // The document.
  DomainReport rep;
  nlohmann::json grounds = nlohmann::json::array();
  nlohmann::json summaries = nlohmann::json::array();  // per ground without its runs (docs markers)
  std::string line;
  for (size_t g = 0; g < opt.grounds.size(); ++g) {
    std::sort(seen[g].begin(), seen[g].end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    nlohmann::json runs = nlohmann::json::array(), bounds = nlohmann::json::array();
    for (const auto& [k, e] : seen[g]) runs.push_back(e.run);
    rep.runs += static_cast<int>(seen[g].size());
    nlohmann::json lo = nullptr, hi = nullptr;
    for (const Bracket& br : brackets) {
      if (br.ground != g) continue;
      const double mid = rounded(0.5 * (br.a + br.b));
      bounds.push_back({{"kind", br.survived_a ? "upper" : "lower"}, {"zeta_scale", mid}, {"bracket", {br.a, br.b}}});
      if (!br.survived_a && lo.is_null()) lo = mid;  // the first fall -> survive change
      if (br.survived_a) hi = mid;                   // the last survive -> fall change
    }
    // The same map at the plant's own friction coefficient (the runs' "mu";
    // the LuGre β on the Hunt-Crossley ground).
    nlohmann::json at_mu = nullptr;
    const nlohmann::json& mu = seen[g].empty() ? nlohmann::json() : seen[g].front().second.run["mu"];
    if (!gait_file.empty() && mu.is_number()) {
      const nlohmann::json p = predict(mu.get<double>());
      at_mu = {{"mu", p["mu"]}, {"zeta_scale_lo", p["zeta_scale_lo"]}, {"zeta_scale_hi", p["zeta_scale_hi"]},
               {"eta_lo", p["eta_lo"]}, {"eta_hi", p["eta_hi"]}};
    }
    grounds.push_back({{"ground", opt.grounds[g].ground},
                       {"predicted_at_plant_mu", at_mu},
                       {"scenario", opt.grounds[g].scenario},
                       {"measured_lo", lo},
                       {"measured_hi", hi},
                       {"survives_at_lo", !seen[g].empty() && seen[g].front().second.survived},
                       {"survives_at_hi", !seen[g].empty() && seen[g].back().second.survived},
                       {"boundaries", bounds},
                       {"runs", runs}});
    nlohmann::json pt = grounds.back();
    pt.erase("runs");
    summaries.push_back(pt);
    auto show = [](const nlohmann::json& v, const char* none) {
      return v.is_number() ? fmt::format("{:.3f}", v.get<double>()) : std::string(none);
    };
    line += fmt::format("  {:<14} measured ({}, {}){}\n", opt.grounds[g].ground, show(lo, "<lo"), show(hi, ">hi"),
                        at_mu.is_null() ? std::string()
                                        : fmt::format("; predicted at the plant's mu {:.3g}: ({:.3f}, {:.3f})",
                                                      at_mu["mu"].get<double>(), at_mu["zeta_scale_lo"].get<double>(),
                                                      at_mu["zeta_scale_hi"].get<double>()));
  }
  rep.doc = {{"predicted", predicted},
             {"range", {opt.lo, opt.hi}},
             {"coarse", opt.coarse},
             {"resolution", opt.resolution},
             {"max_steps", opt.max_steps},
             {"grounds", grounds},
             {"points", summaries}};
  if (!opt.out_dir.empty()) {
    ensureDirectory(opt.out_dir);
    const fs::path json_path = fs::path(opt.out_dir) / "poincare_domain.json";
    writeJsonAtomic(json_path.string(), rep.doc);
    if (opt.plot)
      runPlotScript(json_path, true, common::dataPath("scripts/plot_domain.py"),
                            {(fs::path(opt.out_dir) / "poincare_domain.png").string()});
  }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.text = fmt::format(
      "\nPoincare domain, initial.zeta_scale (survive {} steps; boundaries to {}):\n  {:<14} predicted ({:.3f}, {:.3f}) at the gait's mu {:.3g}\n",
      opt.max_steps, opt.resolution, "gait analyze",
      predicted.value("zeta_scale_lo", std::nan("")), predicted.value("zeta_scale_hi", std::nan("")), predicted.value("mu", std::nan(""))) + line +
      fmt::format("  {} runs, {:.1f} s\n", rep.runs, rep.wall_s);
  return rep;
}

}  // namespace fivelink::harness
