// The engine-timestep speed–accuracy frontier of the main job.
#include "studies/timestep_frontier.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/parallel_for.h"
#include "harness/run/runner.h"
#include "harness/run/session.h"

namespace fivelink::harness {
namespace {

double threadCpuS() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Max over the common indices k >= 1 of |a[k] − b[k]| / |b[k]|; −1 if none.
double maxRelDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = -1.0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t k = 1; k < n; ++k)
    if (std::abs(b[k]) > 0.0) worst = std::max(worst, std::abs(a[k] - b[k]) / std::abs(b[k]));
  return worst;
}

struct PointRun {
  FrontierPoint point;
  std::vector<double> zeta0;
};

PointRun runPoint(const FrontierCase& c, double dt, int max_steps) {
  Scenario s = loadScenario(common::dataPath(c.scenario).string());
  s.plant.timestep = dt;
  if (max_steps > 0 && s.stop.max_steps > max_steps) s.stop.max_steps = max_steps;
  if (c.torso_mass_belief != 1.0) s.controller.mismatch.torso.mass = c.torso_mass_belief;
  PointRun out;
  FrontierPoint& p = out.point;
  p.label = c.label;
  p.use = c.use;
  p.dt_ms = dt * 1e3;
  RunOptions o;
  o.plots = false;
  o.quiet = true;
  double cpu_loop = 0.0;
  const double t0 = threadCpuS();
  o.on_finished = [&](const Session& session) {
    cpu_loop = threadCpuS() - t0;
    if (s.plant.contact != "hunt_crossley") {
      const engine::ContactSoftness soft = session.plant().contactSoftness();
      if (soft.solref[0] < 0) {
        p.sqrt_k_dt = std::sqrt(-soft.solref[0]) * dt;
        p.b_dt = -soft.solref[1] * dt;
        p.euler_index = (p.sqrt_k_dt * p.sqrt_k_dt + 2.0 * p.b_dt) / 4.0;
      }
    }
  };
  const RunResult r = runScenario(s, o);
  p.status = toString(r.status);
  p.note = !r.error.empty() ? r.error : r.fall_detail;
  p.sim_s = r.duration_s;
  p.steps = r.steps;
  p.cpu_ms_per_sim_s = r.duration_s > 0 ? 1e3 * cpu_loop / r.duration_s : 0.0;
  if (r.replay && r.replay->steps_compared > 0) p.zeta0_vs_analytic = r.replay->max_rel;
  if (r.walk) out.zeta0 = r.walk->zeta0;
  if (!r.walking) {
    double worst = 0.0;
    for (const auto& e : r.tracking.coordinates) worst = std::max(worst, e.max_abs);
    if (!r.tracking.coordinates.empty()) p.max_tracking_error = worst;
    if (const ObserverBlock* f = findBlock(r.observed, "force_engine_vs_analytic"))
      p.force_rms_N = std::get<double>(*f->find("rms_N"));
  }
  return out;
}

std::string formatRel(double v) { return v < 0 ? "-" : fmt::format("{:.2e}", v); }

}  // namespace

std::vector<FrontierCase> defaultFrontierCases() {
  return {{"law (40), rigid", "scenarios/dehghani_nominal.toml", "accuracy"},
          {"law (40), soft", "scenarios/dehghani_soft_native.toml", "accuracy"},
          {"law (40), Hunt-Crossley", "scenarios/dehghani_hunt_crossley.toml", "accuracy"},
          {"DSP sliding mode, rigid", "scenarios/muwu_dsp_nominal.toml", "accuracy"},
          {"stair up 20 mm", "scenarios/dehghani_stair20.toml", "survival"},
          {"stair down 20 mm", "scenarios/dehghani_stairdown20.toml", "survival"},
          {"law (40), torso mass belief -10 %", "scenarios/dehghani_nominal.toml", "survival", 0.9},
          {"DSP sliding mode, mismatch", "scenarios/muwu_dsp_mismatch.toml", "survival"}};
}

std::vector<double> defaultFrontierTimesteps() { return {1e-4, 2.5e-4, 5e-4, 1e-3, 2e-3}; }

FrontierReport runTimestepFrontier(const std::vector<FrontierCase>& cases, const std::vector<double>& timesteps_s,
                                   int jobs, int max_steps) {
  if (cases.empty() || timesteps_s.empty())
    throw std::invalid_argument("timestep frontier: needs at least one case and one timestep");
  const auto wall0 = std::chrono::steady_clock::now();
  const size_t n = cases.size() * timesteps_s.size();
  std::vector<PointRun> runs(n);
  // The first failing point (by index) stops the study with its message.
  common::parallelFor(jobs, n, [&](size_t i) {
    try {
      runs[i] = runPoint(cases[i / timesteps_s.size()], timesteps_s[i % timesteps_s.size()], max_steps);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("timestep frontier: ") + e.what());
    }
  });

  FrontierReport report;
  for (double dt : timesteps_s) report.timesteps_ms.push_back(dt * 1e3);
  for (size_t c = 0; c < cases.size(); ++c) {
    const PointRun& finest = runs[c * timesteps_s.size()];
    for (size_t k = 0; k < timesteps_s.size(); ++k) {
      PointRun& r = runs[c * timesteps_s.size() + k];
      if (!r.zeta0.empty() && !finest.zeta0.empty()) r.point.zeta0_vs_finest = maxRelDiff(r.zeta0, finest.zeta0);
      if (r.point.max_tracking_error >= 0 && finest.point.max_tracking_error >= 0)
        r.point.tracking_vs_finest = std::abs(r.point.max_tracking_error - finest.point.max_tracking_error);
      report.points.push_back(r.point);
    }
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return report;
}

nlohmann::json FrontierReport::toJson() const {
  nlohmann::json j;
  j["timesteps_ms"] = timesteps_ms;
  j["wall_s"] = wall_s;
  j["points"] = nlohmann::json::array();
  auto opt = [](double v) { return v < 0 ? nlohmann::json() : nlohmann::json(v); };
  for (const auto& p : points)
    j["points"].push_back({{"case", p.label},
                           {"use", p.use},
                           {"dt_ms", p.dt_ms},
                           {"status", p.status},
                           {"note", p.note},
                           {"sim_s", p.sim_s},
                           {"steps", p.steps},
                           {"cpu_ms_per_sim_s", p.cpu_ms_per_sim_s},
                           {"sqrt_k_dt", p.sqrt_k_dt},
                           {"b_dt", p.b_dt},
                           {"euler_index", p.euler_index},
                           {"zeta0_vs_analytic_max_rel", opt(p.zeta0_vs_analytic)},
                           {"zeta0_vs_finest_max_rel", opt(p.zeta0_vs_finest)},
                           {"max_tracking_error", opt(p.max_tracking_error)},
                           {"tracking_vs_finest", opt(p.tracking_vs_finest)},
                           {"force_check_rms_N", opt(p.force_rms_N)}});
  return j;
}

std::string FrontierReport::text() const {
  std::string out = fmt::format("\n{:<36} {:>6} {:>9} {:>6} {:>9} {:>6} {:>6} {:>10} {:>10} {:>10}  {}\n",
                                "timestep frontier", "dt ms", "status", "steps", "CPU ms/s", "Euler", "b dt",
                                "z0 vs ana", "z0 vs fine", "track err", "note");
  for (const auto& p : points) {
    const std::string track =
        p.max_tracking_error < 0 ? "-" : fmt::format("{:.2e}", p.max_tracking_error);
    out += fmt::format("{:<36} {:>6.2f} {:>9} {:>6} {:>9.0f} {:>6.3f} {:>6.3f} {:>10} {:>10} {:>10}  {}\n", p.label,
                       p.dt_ms, p.status, p.steps, p.cpu_ms_per_sim_s, p.euler_index, p.b_dt,
                       formatRel(p.zeta0_vs_analytic), formatRel(p.zeta0_vs_finest), track,
                       p.note.substr(0, 60));
  }
  return out;
}

}  // namespace fivelink::harness
