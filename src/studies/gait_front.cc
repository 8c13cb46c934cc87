#include "studies/gait_front.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/parallel_for.h"
#include "gait/timescale/gait_design.h"
#include "gait/posture_spec.h"
#include "gait/return_map_fit.h"
#include "gait/steps_to_converge.h"
#include "harness/config/scenario.h"
#include "harness/output/output_files.h"
#include "harness/output/plot_script.h"
#include "harness/run/runner.h"
#include "harness/sweep/sweep.h"

namespace fs = std::filesystem;

namespace fivelink::harness {
namespace {

using Clock = std::chrono::steady_clock;

/// One optimisation of the front: the bound C and what came out.
struct Attempt {
  double c = 0.0;
  bool feasible = false;
  gait::GaitDesign design;
};

/// Feasible: the solver met every design constraint to 1e-4 of its scale
/// (1 µm of clearance, 0.015 N of force, 1e-5 rad: SLSQP stops on XTOL a few
/// 1e-6 outside), the fine analysis (200 panels) finds no failed condition
/// of `gait analyze`, and Δζ² ≤ C (to 1e-6).
bool feasible(const gait::GaitDesign& d, double c, double mu) {
  return d.solver.max_violation <= 1e-4 && gait::gaitFailures(d.analysis, mu).empty() &&
         d.analysis.delta_zeta_sq <= c + 1e-6;
}

/// The chain of optimisations of one posture mode.
class ModeChain {
 public:
  ModeChain(const FrontOptions& o, const gait::PostureSpec& spec, bool free)
      : o_(o), spec_(spec), free_(free) {}

  /// Optimise with bound c, warm-started from `from` (nullptr: cold). SLSQP
  /// started outside the new bound may stop at once (a failed line search):
  /// an infeasible warm start is then retried from the cold start.
  Attempt attempt(double c, const Attempt* from) {
    tried_.push_back(c);
    Attempt a = solve(c, from);
    if (!a.feasible && from) a = solve(c, nullptr);
    (a.feasible ? feasible_ : failed_).push_back(a);
    return a;
  }

  /// Explicit list: the first cold, each later one from the previous feasible.
  void runList(const std::vector<double>& cs) {
    for (double c : cs) attempt(c, feasible_.empty() ? nullptr : &lowest());
  }

  /// Descent from the optimum's Δζ² in coarse steps, bisection of the floor,
  /// then midpoints of the largest Δζ² gaps until min_points distinct gaits.
  void runSearch() {
    Attempt top = attempt(o_.c_unconstrained, nullptr);
    if (!top.feasible) return;
    double c_fail = -1.0;
    for (double c = top.design.analysis.delta_zeta_sq - o_.coarse_step; c > 0.02; c -= o_.coarse_step) {
      if (!attempt(c, &lowest()).feasible) {
        c_fail = c;
        break;
      }
    }
    while (c_fail > 0.0 && dz(lowest()) - c_fail > o_.floor_resolution) {
      const double mid = 0.5 * (dz(lowest()) + c_fail);
      if (!attempt(mid, &lowest()).feasible) c_fail = mid;
    }
    // Fill: the largest gap in Δζ² between neighbours, warm-started from the
    // lower (more constrained) one, whose gait is feasible for the midpoint.
    for (int guard = 0; distinct() < o_.min_points && guard < 3 * o_.min_points; ++guard) {
      sortByDz();
      int best = -1;
      double gap = 1e-3;
      for (size_t i = 0; i + 1 < feasible_.size(); ++i) {
        const double g = dz(feasible_[i]) - dz(feasible_[i + 1]);
        const double mid = 0.5 * (dz(feasible_[i]) + dz(feasible_[i + 1]));
        const bool was_tried = std::any_of(tried_.begin(), tried_.end(),
                                           [&](double t) { return std::abs(t - mid) < 1e-6; });
        if (g > gap && !was_tried) {
          gap = g;
          best = static_cast<int>(i);
        }
      }
      if (best < 0) break;
      const double mid = 0.5 * (dz(feasible_[best]) + dz(feasible_[best + 1]));
      const Attempt from = feasible_[best + 1];
      attempt(mid, &from);
    }
    sortByDz();
    // One point per distinct gait: a bound above the optimum's Δζ² (inactive)
    // repeats it.
    std::vector<Attempt> kept;
    for (const Attempt& a : feasible_)
      if (kept.empty() || dz(kept.back()) - dz(a) > 1e-4) kept.push_back(a);
    feasible_ = kept;
  }

  std::vector<Attempt>& feasiblePoints() { return feasible_; }
  const std::vector<Attempt>& failed() const { return failed_; }

 private:
  static double dz(const Attempt& a) { return a.design.analysis.delta_zeta_sq; }
  const Attempt& lowest() const {
    return *std::min_element(feasible_.begin(), feasible_.end(),
                             [](const Attempt& a, const Attempt& b) { return dz(a) < dz(b); });
  }
  int distinct() const {
    std::vector<double> v;
    for (const Attempt& a : feasible_) v.push_back(dz(a));
    std::sort(v.begin(), v.end());
    int n = v.empty() ? 0 : 1;
    for (size_t i = 1; i < v.size(); ++i) n += v[i] - v[i - 1] > 1e-4;
    return n;
  }
  void sortByDz() {
    std::stable_sort(feasible_.begin(), feasible_.end(),
                     [](const Attempt& a, const Attempt& b) { return dz(a) > dz(b); });
  }
  Attempt solve(double c, const Attempt* from) const {
    gait::OptimizeOptions opt;
    opt.postures = spec_;
    opt.free_postures = free_;
    opt.max_delta_zeta_sq = c;
    opt.max_evals = o_.max_evals;
    if (from) opt.x0 = from->design.solver.x;
    Attempt a;
    a.c = c;
    a.design = gait::designGait(o_.params, opt);
    a.feasible = feasible(a.design, c, opt.mu);
    if (!o_.quiet)
      std::fprintf(stderr, "front: %s C = %.4f (%s) -> dz2 = %.4f, J = %.3f J, %s (%.1f s)\n",
                   free_ ? "free" : "table2", c, from ? "warm" : "cold", a.design.analysis.delta_zeta_sq,
                   a.design.analysis.actuator_work, a.feasible ? "feasible" : "infeasible",
                   a.design.solver.seconds);
    return a;
  }
  const FrontOptions& o_;
  const gait::PostureSpec& spec_;
  bool free_;
  std::vector<Attempt> feasible_, failed_;
  std::vector<double> tried_;
};

std::string tolKey(double tol) { return fmt::format("{:g}", tol); }

nlohmann::json nullable(int steps) { return steps >= 0 ? nlohmann::json(steps) : nlohmann::json(); }

nlohmann::json postureJson(const gait::GaitTargets& t) {
  auto one = [](const gait::PostureTarget& p) {
    return nlohmann::json{{"hip", {p.hip.x(), p.hip.y()}},
                          {"swing_heel", {p.swing_heel.x(), p.swing_heel.y()}},
                          {"torso", p.torso}};
  };
  return {{"mid", one(t.mid)}, {"end", one(t.end)}};
}

/// The gait's design quantities and Poincaré predictions (no engine yet).
nlohmann::json pointJson(const FrontOptions& o, const std::string& mode, const Attempt& a) {
  const gait::GaitAnalysis& an = a.design.analysis;
  nlohmann::json p;
  p["postures"] = mode;
  p["max_delta_zeta_sq"] = a.c;
  p["delta_zeta_sq"] = an.delta_zeta_sq;
  p["work"] = an.actuator_work;
  p["work_net"] = an.work;
  p["eta_star"] = an.eta_star;
  p["zeta0_star"] = an.zeta0_star;
  p["domain"] = {an.domain_lo, an.domain_hi};
  p["mu_needed"] = std::max(an.max_friction_ratio, an.impact_friction_ratio);
  p["max_friction_ratio"] = an.max_friction_ratio;
  p["impact_friction_ratio"] = an.impact_friction_ratio;
  p["min_normal_force"] = an.min_normal_force;
  p["max_abs_torque"] = an.max_abs_torque;
  p["step_time"] = an.step_time;
  nlohmann::json by_tol = nlohmann::json::object();
  int named = -1;
  bool left = false;
  for (double tol : o.tolerances) {
    const gait::PredictedSteps ps = gait::predictedSteps(an.map, o.zeta_scale, tol);
    by_tol[tolKey(tol)] = nullable(ps.steps);
    left = left || ps.left_domain;
  }
  named = gait::predictedSteps(an.map, o.zeta_scale, o.tolerance).steps;
  p["steps_predicted"] = nullable(named);
  p["steps_predicted_by_tol"] = by_tol;
  p["prediction_left_domain"] = left;
  p["posture_values"] = postureJson(a.design.solver.targets);
  p["active_constraints"] = a.design.solver.active;
  p["solver"] = {{"status", a.design.solver.status},
                 {"evaluations", a.design.solver.iterations},
                 {"seconds", a.design.solver.seconds},
                 {"max_scaled_violation", a.design.solver.max_violation}};
  return p;
}

/// The engine run of one gait: law (40) from zeta_scale·ζ0*, long enough for
/// the slowest reported tolerance to converge and settle.
struct EngineJob {
  std::string gait_file;
  int max_steps = 20;
  nlohmann::json result;
};

nlohmann::json engineJson(const FrontOptions& o, const RunResult& r) {
  nlohmann::json e;
  e["status"] = toString(r.status);
  e["touchdowns"] = r.steps;
  if (!r.fall_detail.empty()) e["fall_detail"] = r.fall_detail;
  if (!r.error.empty()) e["error"] = r.error;
  nlohmann::json by_tol = nlohmann::json::object();
  int named = -1;
  if (r.walk) {
    const WalkingResult& w = *r.walk;
    e["zeta0"] = w.zeta0;
    e["settled"] = w.zeta0_settled;
    if (w.zeta0_converged) e["zeta0_converged"] = *w.zeta0_converged;
    if (w.zeta0_offset) e["zeta0_offset"] = *w.zeta0_offset;
    // The run's measured return map (gait/return_map_fit.h), counted at each tolerance.
    const bool ok = r.status == RunStatus::kCompleted;
    auto count = [&w](double tol) {
      gait::ReturnMapOptions fo;
      fo.band = tol;
      return gait::fitReturnMap(w.zeta0, fo).steps_to_converge.value_or(-1);
    };
    for (double tol : o.tolerances) by_tol[tolKey(tol)] = nullable(ok ? count(tol) : -1);
    if (ok) named = count(o.tolerance);
    if (w.convergence.rate) e["rate"] = *w.convergence.rate;
  }
  e["steps_by_tol"] = by_tol;
  e["steps"] = nullable(named);
  return e;
}

}  // namespace

FrontOutcome runGaitFront(const FrontOptions& options) {
  FrontOptions o = options;
  if (o.out_dir.empty()) throw std::invalid_argument("gait front: no output directory");
  if (o.postures_file.empty()) o.postures_file = common::dataPath("models/gaits/table2_postures.toml").string();
  if (o.scenario.empty()) o.scenario = common::dataPath("scenarios/dehghani_perturbed.toml").string();
  if (!(o.zeta_scale >= 0.1 && o.zeta_scale <= 3.0))
    throw std::invalid_argument(fmt::format("gait front: zeta_scale = {} is outside [0.1, 3]", o.zeta_scale));
  for (const std::string& m : o.modes)
    if (m != "table2" && m != "free")
      throw std::invalid_argument(fmt::format("gait front: posture mode '{}' (allowed: table2, free)", m));
  const auto t0 = Clock::now();
  const gait::PostureSpec spec = gait::loadPostureSpec(o.postures_file);
  const toml::table base = readToml(o.scenario);
  ensureDirectory(o.out_dir);
  ensureDirectory((fs::path(o.out_dir) / "gaits").string());
  tuneAllocatorForSweeps();

  // 1. The optimisation chains, one thread per mode.
  std::vector<std::unique_ptr<ModeChain>> chains;
  for (const std::string& m : o.modes) chains.push_back(std::make_unique<ModeChain>(o, spec, m == "free"));
  common::parallelFor(o.jobs, chains.size(), [&](size_t i) {
    if (o.c_values.empty()) chains[i]->runSearch();
    else chains[i]->runList(o.c_values);
  });
  const double t_opt = std::chrono::duration<double>(Clock::now() - t0).count();

  // 2. Points, gait files and the engine runs.
  nlohmann::json points = nlohmann::json::array();
  std::vector<EngineJob> jobs;
  for (size_t mi = 0; mi < chains.size(); ++mi) {
    auto& pts = chains[mi]->feasiblePoints();
    for (size_t k = 0; k < pts.size(); ++k) {
      nlohmann::json p = pointJson(o, o.modes[mi], pts[k]);
      const std::string rel = fmt::format("gaits/{}_{:02d}.json", o.modes[mi], k);
      gait::saveGaitFile((fs::path(o.out_dir) / rel).string(), pts[k].design.file);
      p["gait_file"] = rel;
      p["index"] = k;
      const int slow = gait::predictedSteps(pts[k].design.analysis.map, o.zeta_scale,
                                            *std::min_element(o.tolerances.begin(), o.tolerances.end()))
                           .steps;
      EngineJob j;
      j.gait_file = fs::absolute(fs::path(o.out_dir) / rel).string();
      j.max_steps = std::clamp(slow < 0 ? 30 : slow + 10, 15, 80);
      jobs.push_back(j);
      points.push_back(p);
    }
  }
  const auto t_eng = Clock::now();
  common::parallelFor(o.jobs, jobs.size(), [&](size_t i) {
    toml::table t = base;
    setKey(t, "initial.gait", toml::value<std::string>(jobs[i].gait_file));
    setKey(t, "initial.zeta_scale", toml::value<double>(o.zeta_scale));
    setKey(t, "stop.max_steps", toml::value<int64_t>(jobs[i].max_steps));
    setKey(t, "stop.duration", toml::value<double>(1.5 * jobs[i].max_steps + 2.0));
    setKey(t, "controller.options.analytic_steps", toml::value<int64_t>(0));
    const Scenario s = parseScenario(t, o.scenario);
    RunOptions ro;
    ro.quiet = true;
    ro.plots = false;
    const RunResult r = runScenario(s, ro);
    jobs[i].result = engineJson(o, r);
  });
  const double t_engine = std::chrono::duration<double>(Clock::now() - t_eng).count();

  // 3. Engine steps next to the predicted ones, per point.
  for (size_t i = 0; i < points.size(); ++i) {
    nlohmann::json& p = points[i];
    const nlohmann::json& e = jobs[i].result;
    p["steps_engine"] = e["steps"];
    p["steps_engine_by_tol"] = e["steps_by_tol"];
    p["engine"] = e;
    bool agree = true;
    std::string why;
    for (double tol : o.tolerances) {
      const auto& sp = p["steps_predicted_by_tol"][tolKey(tol)];
      const auto& se = p["steps_engine_by_tol"][tolKey(tol)];
      if (!sp.is_number() || !se.is_number()) {
        agree = false;
        why += fmt::format("{}{} %: no count ({})", why.empty() ? "" : "; ", 100 * tol,
                           !se.is_number() ? (e["status"] != "completed" ? "engine run " + e["status"].get<std::string>()
                                                                         : std::string("engine not settled"))
                                           : std::string("prediction left D_p"));
      } else if (std::abs(sp.get<int>() - se.get<int>()) > 2) {
        agree = false;
        why += fmt::format("{}{} %: engine {} vs predicted {}", why.empty() ? "" : "; ", 100 * tol,
                           se.get<int>(), sp.get<int>());
      }
    }
    p["steps_within_2"] = agree;
    if (!agree && e["status"] != "completed") {
      p["note"] = fmt::format("{}: {}", why, e.value("fall_detail", e.value("error", std::string())));
    } else if (!agree) {
      const double off = e.value("zeta0_offset", std::nan(""));
      p["note"] = fmt::format(
          "{}; the engine's fixed point is {:+.1f} % from zeta0* (rigid-impact impulse ratio "
          "|Lambda_t|/Lambda_n = {:.2f}: the closer to the plant's friction, the more the engine's "
          "impact slides instead of sticking as the impact map assumes)",
          why, 100 * off, p["impact_friction_ratio"].get<double>());
    }
  }

  // 4. Per-mode summary and the answer to "about claim_steps steps".
  nlohmann::json modes = nlohmann::json::object();
  std::optional<size_t> best;
  std::map<std::string, double> min_work;
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string m = points[i]["postures"];
    const double w = points[i]["work"];
    if (!min_work.count(m) || w < min_work[m]) min_work[m] = w;
  }
  double min_all = 1e300;
  for (const auto& [m, w] : min_work) min_all = std::min(min_all, w);
  for (auto& p : points) {
    p["work_relative_to_mode_min"] = p["work"].get<double>() / min_work[p["postures"]];
    p["work_relative_to_min"] = p["work"].get<double>() / min_all;
  }
  for (size_t mi = 0; mi < chains.size(); ++mi) {
    const std::string& m = o.modes[mi];
    nlohmann::json s;
    size_t n = 0;
    std::optional<size_t> low;
    for (size_t i = 0; i < points.size(); ++i) {
      if (points[i]["postures"] != m) continue;
      ++n;
      if (!low || points[i]["delta_zeta_sq"].get<double>() < points[*low]["delta_zeta_sq"].get<double>()) low = i;
    }
    s["feasible_points"] = n;
    nlohmann::json failed = nlohmann::json::array();
    for (const Attempt& a : chains[mi]->failed())
      failed.push_back({{"max_delta_zeta_sq", a.c},
                        {"delta_zeta_sq", a.design.analysis.delta_zeta_sq},
                        {"solver_status", a.design.solver.status},
                        {"max_scaled_violation", a.design.solver.max_violation},
                        {"failures", gait::gaitFailures(a.design.analysis, 0.5)},
                        {"active_constraints", a.design.solver.active}});
    s["infeasible_attempts"] = failed;
    if (low) {
      s["lowest_delta_zeta_sq"] = points[*low]["delta_zeta_sq"];
      s["lowest_point_index"] = points[*low]["index"];
      s["active_at_lowest"] = points[*low]["active_constraints"];
    }
    if (min_work.count(m)) s["min_work"] = min_work[m];
    modes[m] = s;
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& se = points[i]["steps_engine"];
    if (!se.is_number() || se.get<int>() > o.claim_steps) continue;
    if (!best || points[i]["work"].get<double>() < points[*best]["work"].get<double>()) best = i;
  }
  nlohmann::json answer;
  answer["claim"] = fmt::format("converges within {} touchdowns from {} zeta0* (seed 002: about 4)",
                                o.claim_steps, o.zeta_scale);
  answer["tolerance"] = o.tolerance;
  answer["counted_on"] = "MuJoCo, law (40), the scenario " + fs::path(o.scenario).filename().string();
  if (best) {
    const nlohmann::json& p = points[*best];
    answer["exists"] = true;
    answer["point"] = {{"postures", p["postures"]}, {"index", p["index"]}, {"gait_file", p["gait_file"]}};
    answer["delta_zeta_sq"] = p["delta_zeta_sq"];
    answer["work"] = p["work"];
    answer["work_relative_to_min"] = p["work_relative_to_min"];
    answer["work_relative_to_mode_min"] = p["work_relative_to_mode_min"];
    answer["steps_engine"] = p["steps_engine"];
    answer["steps_predicted"] = p["steps_predicted"];
  } else {
    answer["exists"] = false;
    std::optional<size_t> low;
    for (size_t i = 0; i < points.size(); ++i)
      if (!low || points[i]["delta_zeta_sq"].get<double>() < points[*low]["delta_zeta_sq"].get<double>()) low = i;
    if (low) {
      answer["lowest_delta_zeta_sq"] = points[*low]["delta_zeta_sq"];
      answer["lowest_point"] = {{"postures", points[*low]["postures"]}, {"index", points[*low]["index"]}};
      answer["active_at_lowest"] = points[*low]["active_constraints"];
      answer["steps_engine_at_lowest"] = points[*low]["steps_engine"];
    }
  }

  nlohmann::json front;
  front["description"] =
      "seed 002 gait design with delta_zeta_sq <= C (max_delta_zeta_sq), C from the unconstrained "
      "optimum down to the lowest feasible value; each gait walked on MuJoCo (law 40) from "
      "initial.zeta_scale = zeta_scale; steps = touchdowns until zeta0 stays within the tolerance "
      "of the fixed point (map: zeta0*, engine: the run's measured fixed point, gait/return_map_fit.h)";
  front["params"] = o.params;
  front["postures_file"] = fs::path(o.postures_file).filename().string();
  front["scenario"] = fs::path(o.scenario).filename().string();
  front["zeta_scale"] = o.zeta_scale;
  front["tolerance"] = o.tolerance;
  front["tolerances"] = o.tolerances;
  front["work_unit"] = "J per step: integral of sum_j |omega_j u_j| (eq. 32 per actuator)";
  front["points"] = points;
  front["modes"] = modes;
  front["answer"] = answer;
  front["wall_s"] = {{"optimisation", t_opt}, {"engine", t_engine}};
  writeJsonAtomic((fs::path(o.out_dir) / "front.json").string(), front);
  if (o.plot) {
    const int rc = runPlotScript(o.out_dir, true, common::dataPath("scripts/plot_front.py"));
    if (rc != 0) throw std::runtime_error(fmt::format("gait front: scripts/plot_front.py exited with {}", rc));
  }

  FrontOutcome out;
  out.front = front;
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  for (const auto& [m, s] : modes.items())
    out.text += fmt::format("gait front {:<7} {:>3} feasible points, lowest dz2 {}, min work {} J\n", m,
                            s["feasible_points"].get<size_t>(),
                            s.contains("lowest_delta_zeta_sq") ? fmt::format("{:.3f}", s["lowest_delta_zeta_sq"].get<double>()) : "-",
                            s.contains("min_work") ? fmt::format("{:.2f}", s["min_work"].get<double>()) : "-");
  out.text += best ? fmt::format("gait front: cheapest gait within {} steps at {:g} %: {} #{}, dz2 {:.3f}, "
                                 "work {:.2f} J = {:.2f}x the minimum\n",
                                 o.claim_steps, 100 * o.tolerance, answer["point"]["postures"].get<std::string>(),
                                 answer["point"]["index"].get<int>(), answer["delta_zeta_sq"].get<double>(),
                                 answer["work"].get<double>(), answer["work_relative_to_min"].get<double>())
                   : fmt::format("gait front: no gait within {} steps at {:g} %\n", o.claim_steps, 100 * o.tolerance);
  return out;
}

}  // namespace fivelink::harness
