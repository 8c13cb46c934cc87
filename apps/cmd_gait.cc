// `fivelink gait optimize|analyze|front`: seed 002 stable-gait design (§3.2, eqs. (12)-(34))
// and the front of actuator work against convergence rate (studies/gait_front.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command_registry.h"
#include "common/data_paths.h"
#include "hybrid/analytic_hybrid_sim.h"
#include "hybrid/hzd_hybrid_sim.h"
#include "controllers/walking/time_scale_tracker.h"
#include "gait/timescale/gait_analysis.h"
#include "gait/gait_file.h"
#include "gait/timescale/gait_report.h"
#include "gait/hzd/hzd_design.h"
#include "gait/hzd/hzd_gait_file.h"
#include "gait/hzd/hzd_report.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "cli_options.h"
#include "gait_simulate_gains.h"
#include "gait/inverse_kinematics.h"
#include "gait/timescale/gait_design.h"
#include "gait/timescale/optimize.h"
#include "gait/posture_spec.h"
#include "gait/report_value.h"
#include "studies/gait_front.h"
#include "model/five_link_model.h"
#include "model/params.h"
#include "model/robot_file.h"
#include "model/robot_hash.h"
#include "gait/gait_robot.h"

namespace {

using namespace fivelink;

struct OptimizeArgs {
  std::string params = "dehghani";
  double step = 0.0;  ///< 0: the posture file's step_length
  double mu = 0.0;    ///< given with --mu; else the robot file's sliding friction
  bool mu_given = false;
  std::string out;
  int max_evals = 3000;
  std::string postures;  ///< posture file; default models/gaits/table2_postures.toml
  bool free_postures = false;
  double max_delta_zeta_sq = 0.95;
  /// Constraint margins (gait::OptimizeOptions; defaults are the dehghani design's).
  double mu_margin = 0.05, min_normal_force_frac = 0.2, min_forward = 0.5, clearance = 0.01,
         max_torso = 0.3;
  /// --method hzd (gait/hzd/hzd_design.h): Bézier degree, speed target, start gait.
  std::string method = "time_scale";
  int degree = 7;
  double speed = 0.0;
  std::string start;
};

struct FrontArgs {
  harness::FrontOptions o;
  std::string modes = "table2,free";
  std::string c_values;
};

/// "a,b,c" -> {a, b, c}; throws naming the option on a bad entry.
std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i <= s.size()) {
    const size_t j = std::min(s.find(',', i), s.size());
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

/// Posture file of `gait optimize` / `gait front`: the option or the data root's Table 2 file.
std::string postureFile(const std::string& given) {
  return given.empty() ? fivelink::common::dataPath("models/gaits/table2_postures.toml").string() : given;
}

struct AnalyzeArgs {
  std::string file;
  std::string robot;  ///< analyse on this robot instead of the gait's own (a robot name or path)
  bool json = false;
  std::string plots;
  int panels = 200;
  int simulate = 10;
  double tol = 1e-2;
  std::string scenario;              ///< --scenario: the gains of its [controller.options]
  std::vector<std::string> options;  ///< --option KEY=VALUE
};

/// Relative |simulated − predicted| / predicted of the cycle measure (ζ0 of
/// a time-scale gait, σ⁺ of an HZD gait) over the simulated steps within
/// which `--simulate` says ok (docs/cli.md "gait analyze"): the map is exact
/// for the zero dynamics of a gait that the law keeps on its orbit, so what
/// the simulation adds is the integration error (RK4, ~1e-6) and the
/// tracking error the finite gains leave after each impact.
constexpr double kSimulateBand = 0.01;

/// "ok": the simulation ran all its steps and stayed within kSimulateBand.
void judgeSimulation(nlohmann::json& j, bool ran, double max_rel) {
  j["band"] = kSimulateBand;
  j["max_rel_difference"] = gait::reportNumber(max_rel);
  j["ok"] = ran && std::isfinite(max_rel) && max_rel <= kSimulateBand;
  if (ran && !(max_rel <= kSimulateBand)) j["failure"] = fmt::format("beyond the band {}", kSimulateBand);
}

/// {"from": SOURCE, KEY: value...} of the gains the simulation used.
nlohmann::json simulateGainsJson(const apps::SimulateGains& g, const std::vector<std::string>& keys) {
  nlohmann::json j;
  j["from"] = g.source;
  for (const std::string& k : keys) j[k] = g.options.number(k);
  return j;
}

/// The text line of the two simulations: relative difference, band and verdict of each.
std::string simulationText(const nlohmann::json& h, const char* first, const char* second, const char* what) {
  auto one = [&](const nlohmann::json& r) {
    if (!r.contains("ok")) return std::string("n/a (no periodic orbit)");
    return fmt::format("{} ({})", gait::ratioText(r, "max_rel_difference", "{:.1e}"),
                       r["ok"].get<bool>() ? "ok" : "NOT ok: " + r.value("failure", std::string()));
  };
  std::string gains;
  for (const auto& [k, v] : h["gains"].items())
    if (k != "from") gains += fmt::format(" {} {}", k, v.get<double>());
  return fmt::format("  hybrid sim vs map  {} {} / {}  (band {}; gains{}, {})\n", what, one(h[first]), one(h[second]),
                     kSimulateBand, gains, h["gains"]["from"].get<std::string>());
}

/// ζ0 sequence of the analytic hybrid simulation (RK4 + law 40 + impact map)
/// started on the gait at η0 = factor·η*, next to the Poincaré prediction.
nlohmann::json hybridCheck(const model::FiveLinkModel& m, const gait::GaitFile& g, const gait::GaitAnalysis& a,
                           const controllers::Options& gains, double factor, int steps) {
  nlohmann::json j;
  j["eta0_over_eta_star"] = factor;
  if (!std::isfinite(a.eta_star)) return j;
  const controllers::TimeScaleTracker tracker(
      m, g.trajectory, {.kv = gains.number("kv"), .kp = gains.number("kp")},
      gains.string("late_touchdown") == "quintic" ? controllers::PastEnd::kQuintic : controllers::PastEnd::kQuadratic);
  const double zeta0 = std::sqrt(a.delta_zeta_sq * factor * a.eta_star);
  const gait::TrajectoryPoint p0 = g.trajectory.eval(0.0);
  const double b0 = (m.chain(g.stance).massMatrix(p0.q) * p0.dq).sum();
  const double sdot = zeta0 / b0;
  model::ChainState x0{p0.q, p0.dq * sdot};
  controllers::HybridSimOptions opt;
  opt.steps = steps;
  const auto r = controllers::simulateHybrid(m, tracker, x0, g.stance, {0.0, sdot}, opt);
  nlohmann::json sim = nlohmann::json::array(), pred = nlohmann::json::array();
  double z_pred = zeta0, max_diff = 0.0, max_rel = 0.0;
  for (size_t k = 0; k < r.zeta_after.size(); ++k) {
    z_pred = std::sqrt(a.delta_zeta_sq * (z_pred * z_pred - a.phi2_1));
    sim.push_back(r.zeta_after[k]);
    pred.push_back(z_pred);
    max_diff = std::max(max_diff, std::abs(z_pred - r.zeta_after[k]));
    max_rel = std::max(max_rel, std::abs(z_pred - r.zeta_after[k]) / std::abs(z_pred));
  }
  j["zeta0_start"] = zeta0;
  j["zeta0_simulated"] = sim;
  j["zeta0_predicted"] = pred;
  j["max_abs_difference"] = max_diff;
  judgeSimulation(j, r.ok, max_rel);
  if (!r.ok) j["failure"] = r.failure;
  return j;
}

/// The time-scale gait an HZD design starts from: --start, else the first (in
/// name order) models/gaits/<robot>_step*.json designed for this robot.
std::string hzdStartGait(const OptimizeArgs& args, const model::RobotDescription& robot) {
  if (!args.start.empty()) return args.start;
  const std::filesystem::path dir = fivelink::common::dataPath("models/gaits");
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(robot.params.name + "_step", 0) == 0 && e.path().extension() == ".json") names.push_back(e.path().string());
  }
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) {
    const gait::GaitFile g = gait::loadGaitFile(n);
    if (gait::robotMismatch(g, n, robot).empty()) return n;
  }
  throw std::invalid_argument(fmt::format(
      "gait optimize --method hzd: no time-scale gait {}/{}_step*.json of robot '{}' to start from; give --start GAIT.json",
      dir.string(), robot.params.name, robot.params.name));
}

int runOptimizeHzd(const OptimizeArgs& args, const model::RobotDescription& robot) {
  const std::string start_path = hzdStartGait(args, robot);
  const gait::GaitFile start = gait::loadGaitFile(start_path);
  const std::string mismatch = gait::robotMismatch(start, start_path, robot);
  if (!mismatch.empty()) throw std::invalid_argument(fmt::format("gait optimize --start: {}", mismatch));
  gait::HzdDesignOptions o;
  o.degree = args.degree;
  o.step = args.step;
  o.speed = args.speed;
  o.mu = args.mu;
  o.mu_margin = args.mu_margin;
  o.min_normal_force_frac = args.min_normal_force_frac;
  o.clearance = args.clearance;
  o.max_evals = args.max_evals;
  o.torque_limit = robot.torque_limit;
  o.max_delta_sq = args.max_delta_zeta_sq;
  std::fprintf(stderr, "gait optimize --method hzd: %s (%s), degree %d, start %s, mu %g ...\n",
               robot.params.name.c_str(), robot.path.c_str(), o.degree, start_path.c_str(), o.mu);
  // Recorded relative to the data root when it is under it: the file does not depend on the checkout's place.
  std::string recorded = start_path;
  {
    std::error_code ec;
    const std::filesystem::path rel =
        std::filesystem::relative(std::filesystem::absolute(start_path), fivelink::common::dataRoot(), ec);
    if (!ec && !rel.empty() && rel.begin()->string() != "..") recorded = rel.generic_string();
  }
  const gait::HzdDesign d = gait::designHzdGait(robot, start, recorded, o);
  gait::saveHzdGaitFile(args.out, d.file);
  const gait::HzdAnalysis& a = d.analysis;
  std::fprintf(stderr,
               "gait optimize --method hzd: %s after %d evaluations (%.1f s): delta^2_zero = %.4f, zeta2-* = %.3f, "
               "sigma+* = %.3f, step %.4f m, cost %.3f (start %.3f) N^2 m s, max violation %.2g -> %s\n",
               d.status.c_str(), d.evaluations, d.seconds, a.delta_sq_zero, a.zeta2_minus_star, a.sigma_plus_star,
               a.step_length, d.cost, d.start_cost, d.max_violation, args.out.c_str());
  const auto failures = gait::hzdFailures(a, o.mu);
  for (const auto& f : failures) std::fprintf(stderr, "gait optimize: FAILED %s\n", f.c_str());
  return failures.empty() ? 0 : 3;
}

int runOptimize(OptimizeArgs args) {
  const model::RobotDescription robot = model::loadRobot(args.params);
  // Without --mu the design uses the robot's own ground: its sliding friction coefficient.
  if (!args.mu_given) args.mu = robot.friction[0];
  if (args.method == "hzd") return runOptimizeHzd(args, robot);
  if (args.degree != 7 || args.speed != 0.0 || !args.start.empty())
    throw std::invalid_argument("gait optimize: --degree, --speed and --start need --method hzd");
  if (!(args.max_delta_zeta_sq > 0.0 && args.max_delta_zeta_sq < 1.0))
    throw std::invalid_argument(fmt::format(
        "gait optimize: --max-delta-zeta-sq = {} is outside (0, 1)", args.max_delta_zeta_sq));
  if (!(args.step == 0.0 || (args.step > 0.0 && args.step <= 0.6)))
    throw std::invalid_argument(fmt::format("gait optimize: --step = {} m is outside (0, 0.6]", args.step));
  auto range = [](const char* option, double v, bool ok, const char* allowed) {
    if (!ok) throw std::invalid_argument(fmt::format("gait optimize: {} = {} is outside {}", option, v, allowed));
  };
  range("--mu", args.mu, args.mu > 0.0 && args.mu <= 10.0, "(0, 10]");
  range("--mu-margin", args.mu_margin, args.mu_margin >= 0.0 && args.mu_margin < args.mu, "[0, mu)");
  range("--min-normal-force", args.min_normal_force_frac,
        args.min_normal_force_frac >= 0.0 && args.min_normal_force_frac < 1.0, "[0, 1)");
  range("--min-forward", args.min_forward, args.min_forward >= 0.0 && args.min_forward <= 100.0, "[0, 100]");
  range("--clearance", args.clearance, args.clearance >= 0.0 && args.clearance <= 0.5, "[0, 0.5] m");
  range("--max-torso", args.max_torso, args.max_torso > 0.0 && args.max_torso <= 1.5, "(0, 1.5] rad");
  gait::OptimizeOptions o;
  const gait::PostureSpec spec = gait::loadPostureSpec(postureFile(args.postures));
  o.postures = spec.atStep(args.step > 0.0 ? args.step : spec.step_length);
  o.free_postures = args.free_postures;
  o.max_delta_zeta_sq = args.max_delta_zeta_sq;
  o.mu = args.mu;
  o.max_evals = args.max_evals;
  o.mu_margin = args.mu_margin;
  o.min_normal_force_frac = args.min_normal_force_frac;
  o.min_forward = args.min_forward;
  o.clearance = args.clearance;
  o.max_torso = args.max_torso;
  const std::string mu_source =
      args.mu_given ? "--mu" : fmt::format("contact.friction[0] of {}", robot.path);
  std::fprintf(stderr, "gait optimize: %s (%s), step %.3f m, mu %g (%s), dz2 <= %.4f, %s postures ...\n",
               robot.params.name.c_str(), robot.path.c_str(), o.postures.step_length, args.mu,
               mu_source.c_str(), args.max_delta_zeta_sq, args.free_postures ? "free" : "fixed");
  const gait::GaitDesign d = gait::designGait(args.params, o);
  gait::saveGaitFile(args.out, d.file);
  const gait::GaitAnalysis& a = d.analysis;
  std::fprintf(stderr,
               "gait optimize: %s after %d evaluations (%.1f s): dz2 = %.4f, eta* = %.3f, "
               "zeta0* = %.3f (seed sign %.3f), J = %.3f J -> %s\n",
               d.solver.status.c_str(), d.solver.iterations, d.solver.seconds, a.delta_zeta_sq,
               a.eta_star, a.zeta0_star, -a.zeta0_star, a.actuator_work, args.out.c_str());
  const auto failures = gait::gaitFailures(a, args.mu);
  for (const auto& f : failures) std::fprintf(stderr, "gait optimize: FAILED %s\n", f.c_str());
  return failures.empty() ? 0 : 3;  // 3: the design fails a condition (docs/cli.md)
}

int runFront(FrontArgs& a) {
  if (!(a.o.min_points >= 2 && a.o.min_points <= 100))
    throw std::invalid_argument(fmt::format("gait front: --points = {} is outside [2, 100]", a.o.min_points));
  if (!(a.o.jobs >= 1 && a.o.jobs <= 256))
    throw std::invalid_argument(fmt::format("gait front: --jobs = {} is outside [1, 256]", a.o.jobs));
  a.o.modes = splitList(a.modes);
  for (const std::string& c : splitList(a.c_values)) {
    char* end = nullptr;
    const double v = std::strtod(c.c_str(), &end);
    if (end == c.c_str() || *end != '\0' || !(v > 0.0 && v < 1.0))
      throw std::invalid_argument(fmt::format("gait front: --c entry '{}' is not a number in (0, 1)", c));
    a.o.c_values.push_back(v);
  }
  const harness::FrontOutcome r = harness::runGaitFront(a.o);
  std::cout << r.text << fmt::format("gait front: {:.1f} s -> {}/front.json\n", r.wall_s, a.o.out_dir);
  return 0;
}

/// The robot `gait analyze` works on: --robot when given (a note on stderr
/// when it is not the gait's robot), else the robot the gait records.
model::RobotDescription analysisRobot(const AnalyzeArgs& args, const gait::GaitFile& g) {
  if (args.robot.empty())
    return gait::loadGaitRobot(g, args.file, "give --robot FILE to analyse the gait on a robot of your choice");
  model::RobotDescription robot = model::loadRobot(args.robot);
  std::string mismatch;
  try {
    mismatch = gait::robotMismatch(g, args.file, robot);
  } catch (const std::invalid_argument&) {
    mismatch = fmt::format("gait {} names robot '{}', which is not under models/robots/", args.file, g.robot.name);
  }
  if (!mismatch.empty())
    std::fprintf(stderr, "gait analyze: note: %s; analysing it on --robot %s as asked\n", mismatch.c_str(),
                 args.robot.c_str());
  return robot;
}

/// σ after each impact of the analytic hybrid simulation under the HZD law
/// (exact model) started on the manifold at σ⁺ = factor·σ⁺*, next to the map's prediction.
nlohmann::json hzdHybridCheck(const model::FiveLinkModel& m, const gait::HzdGaitFile& g, const gait::HzdAnalysis& a,
                              const controllers::Options& gains, double factor, int steps) {
  nlohmann::json j;
  j["sigma_plus_over_star"] = factor;
  if (!a.exists) return j;
  const controllers::HzdOutputLaw law(
      m, g.gait, {.kp = gains.number("kp"), .kd = gains.number("kd"), .epsilon = gains.number("epsilon")});
  const gait::TrajectoryPoint p = g.gait.manifold(g.gait.thetaPlus());
  const double sigma0 = factor * a.sigma_plus_star;
  const double inertia = (m.chain(g.stance).massMatrix(p.q) * p.dq).sum();
  controllers::HzdSimOptions opt;
  opt.steps = steps;
  opt.dt = 5e-4;
  const auto r = controllers::simulateHzd(m, law, {p.q, p.dq * (sigma0 / inertia)}, g.stance, opt);
  nlohmann::json sim = nlohmann::json::array(), pred = nlohmann::json::array();
  double z2 = 0.5 * sigma0 * sigma0, max_rel = 0.0;
  for (size_t k = 0; k < r.zeta_after.size(); ++k) {
    z2 = a.delta_sq_zero * (z2 - a.v_zero_minus);
    const double predicted = z2 > 0.0 ? std::sqrt(2.0 * z2) : std::nan("");
    sim.push_back(r.zeta_after[k]);
    pred.push_back(predicted);
    max_rel = std::max(max_rel, std::abs(r.zeta_after[k] - predicted) / predicted);
  }
  j["sigma_plus_simulated"] = sim;
  j["sigma_plus_predicted"] = pred;
  judgeSimulation(j, r.ok, max_rel);
  if (!r.ok) j["failure"] = r.failure;
  return j;
}

int runAnalyzeHzd(const AnalyzeArgs& args, const nlohmann::json& doc) {
  const gait::HzdGaitFile g = gait::parseHzdGait(doc, args.file);
  const gait::GaitFile shell = gait::robotShell(g);
  const model::RobotDescription robot = analysisRobot(args, shell);
  const model::FiveLinkModel m(robot.params);
  gait::HzdAnalysisOptions ao;
  ao.panels = args.panels;
  ao.mu = g.mu;
  const gait::HzdAnalysis a = gait::analyzeHzdGait(m, g.gait, g.stance, ao);
  nlohmann::json j = gait::hzdAnalysisJson(a, g.mu, args.tol);
  j["file"] = args.file;
  j["robot"] = {{"name", robot.params.name}, {"file", robot.path}, {"hash", model::robotHash(robot)}};
  if (args.simulate > 0) {
    const apps::SimulateGains gains = apps::simulateGains("hzd", args.scenario, args.options);
    j["hybrid_sim"] = {{"gains", simulateGainsJson(gains, {"kp", "kd", "epsilon"})},
                       {"from_0.8_sigma_plus_star", hzdHybridCheck(m, g, a, gains.options, 0.8, args.simulate)},
                       {"from_1.2_sigma_plus_star", hzdHybridCheck(m, g, a, gains.options, 1.2, args.simulate)}};
  }
  if (args.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("hzd gait {} (robot {}, {}; Bezier degree {})\n", args.file, robot.params.name,
                             robot.path, g.gait.degree())
              << gait::hzdAnalysisText(j);
    if (j.contains("hybrid_sim"))
      std::cout << simulationText(j["hybrid_sim"], "from_0.8_sigma_plus_star", "from_1.2_sigma_plus_star",
                                  "max relative |dsigma+|");
    for (const auto& f : j["failures"]) std::cout << "  FAILED: " << f.get<std::string>() << "\n";
  }
  return j["failures"].empty() ? 0 : 3;  // 3: a condition fails (docs/cli.md)
}

int runAnalyze(const AnalyzeArgs& args) {
  const nlohmann::json doc = gait::readGaitDocument(args.file);
  if (gait::isHzdGaitDocument(doc)) return runAnalyzeHzd(args, doc);
  const gait::GaitFile g = gait::parseGait(doc, args.file);
  const model::RobotDescription robot = analysisRobot(args, g);
  const bool seed002 = gait::isSeed002Robot(robot);
  const model::FiveLinkModel m(robot.params);
  gait::AnalysisOptions ao;
  ao.panels = args.panels;
  ao.mu = g.mu;
  const gait::GaitAnalysis a = gait::analyzeGait(m, g.trajectory, ao, g.stance);
  nlohmann::json j = gait::analysisJson(a, g.mu, args.tol);
  j["file"] = args.file;
  j["robot"] = {{"name", robot.params.name}, {"file", robot.path}, {"hash", model::robotHash(robot)}};
  if (!seed002)  // the sign note compares with seed 002's number, which belongs to its robot only
    j["zeta_sign_note"] =
        "zeta0_star: angular momentum about the stance foot just after impact, our sign (forward rotation "
        "positive, model::ChainModel::zeta); zeta0_star_seed_sign is the same with seed 002's sign";
  if (args.simulate > 0) {
    const apps::SimulateGains gains = apps::simulateGains("law40", args.scenario, args.options);
    j["hybrid_sim"] = {{"gains", simulateGainsJson(gains, {"kv", "kp"})},
                       {"from_0.5_eta_star", hybridCheck(m, g, a, gains.options, 0.5, args.simulate)},
                       {"from_1.5_eta_star", hybridCheck(m, g, a, gains.options, 1.5, args.simulate)}};
  }
  if (!args.plots.empty()) {
    gait::writeGaitCsv(args.plots, a);
    // The Debian python3 has matplotlib; a python3 earlier on PATH may not.
    const std::string python =
        std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string cmd = fmt::format("{} '{}' '{}'", python,
                                        fivelink::common::dataPath("scripts/plot_gait.py").string(), args.plots);
    if (std::system(cmd.c_str()) != 0)
      throw std::runtime_error(fmt::format("gait analyze: plotting failed: {}", cmd));
  }
  if (args.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    const auto& sc = j["steps_to_converge"];
    std::cout << fmt::format(
        "gait {} (robot {}, {})\n"
        "  delta_zeta_sq      {:.6f}  (stable: {})\n"
        "  phi2(1)            {:.6f}  (error estimate {:.2e})\n"
        "  eta*               {:.6f}  domain ({:.4f}, {:.4f})\n"
        "  zeta0*             {:.6f}  (seed sign {:.6f}{})\n"
        "  domain margin      {:.6f}\n"
        "  max |Ft|/Fn        {}  (mu {})\n"
        "  impact |Lt|/Ln     {}  (mu {})\n"
        "  Fn range           [{:.2f}, {:.2f}] N\n"
        "  forward margin     {:.4f} kg m^2\n"
        "  swing clearance    min interior {:.4f} m, peak {:.4f} m at s = {:.3f}\n"
        "  work (eq. 32)      {:.3f} J   actuator work {:.3f} J\n"
        "  step time          {:.4f} s   sdot0 {:.4f} 1/s\n"
        "  steps to converge  {} from 0.5 eta*, {} from 1.5 eta* (tol {})\n",
        args.file, robot.params.name, robot.path, a.delta_zeta_sq, a.stable, a.phi2_1, a.phi2_1_error,
        a.eta_star, a.domain_lo, a.domain_hi, a.zeta0_star, -a.zeta0_star,
        seed002 ? "; seed 002 reports -8.01" : "", a.domain_margin, gait::ratioText(a.max_friction_ratio, "{:.4f}"), g.mu,
        gait::ratioText(a.impact_friction_ratio, "{:.4f}"), g.mu, a.min_normal_force, a.max_normal_force, a.forward_margin,
        a.min_interior_clearance, a.peak_clearance, a.s_peak_clearance, a.work,
        a.actuator_work, a.step_time, a.sdot0, sc["from_0.5_eta_star"]["steps"].dump(),
        sc["from_1.5_eta_star"]["steps"].dump(), args.tol);
    if (j.contains("hybrid_sim"))
      std::cout << simulationText(j["hybrid_sim"], "from_0.5_eta_star", "from_1.5_eta_star",
                                  "max relative |dzeta0|");
    for (const auto& f : j["failures"]) std::cout << "  FAILED: " << f.get<std::string>() << "\n";
  }
  return j["failures"].empty() ? 0 : 3;  // 3: a condition fails (docs/cli.md)
}

std::function<int()> setupGait(CLI::App& parent) {
  auto* gait = parent.add_subcommand("gait", "seed 002 gait design: optimise / analyse gaits");
  gait->require_subcommand(1);
  auto oa = std::make_shared<OptimizeArgs>();
  auto* opt = gait->add_subcommand("optimize", "optimise a stable gait (seed 002 §3.2)");
  fivelink::apps::addRobotOption(opt, oa->params, "--params", false);
  opt->add_option("--step", oa->step, "step length (m), (0, 0.6]; default: the posture file's");
  opt->add_option("--mu", oa->mu, "static friction coefficient, (0, 10]; default: the robot file's contact.friction[0]")
      ->each([oa](const std::string&) { oa->mu_given = true; });
  opt->add_option("--max-evals", oa->max_evals, "SLSQP evaluation limit")->capture_default_str();
  opt->add_option("--method", oa->method, "time_scale (seed 002 law (40) gait) or hzd (Bezier virtual constraints)")
      ->check(CLI::IsMember({"time_scale", "hzd"}))
      ->capture_default_str();
  opt->add_option("--degree", oa->degree, "hzd: Bezier degree M, [4, 12]")->capture_default_str();
  opt->add_option("--speed", oa->speed, "hzd: walking speed (m/s), (0, 5], instead of --step");
  opt->add_option("--start", oa->start,
                  "hzd: the time-scale gait to fit first; default models/gaits/<robot>_step*.json");
  opt->add_option("--out", oa->out, "output gait file (.json)")->required();
  opt->add_option("--postures", oa->postures,
                  "posture file (TOML, gait/posture_spec.h); default models/gaits/table2_postures.toml");
  opt->add_flag("--free-postures", oa->free_postures,
                "free the boundary postures within the posture file's [free] bounds");
  opt->add_option("--max-delta-zeta-sq", oa->max_delta_zeta_sq,
                  "convergence-rate bound: delta_zeta_sq <= C, (0, 1)")
      ->capture_default_str();
  opt->add_option("--mu-margin", oa->mu_margin,
                  "friction margin: design for |Ft| <= (mu - margin) Fn, [0, mu)")
      ->capture_default_str();
  opt->add_option("--min-normal-force", oa->min_normal_force_frac,
                  "Fn >= this * m g over the domain range, [0, 1)")
      ->capture_default_str();
  opt->add_option("--min-forward", oa->min_forward,
                  "forward-motion margin B_perp D q' >= this (kg m^2), eq. (14), [0, 100]")
      ->capture_default_str();
  opt->add_option("--clearance", oa->clearance,
                  "swing-foot height >= this * 4 s (1 - s) (m), [0, 0.5]")
      ->capture_default_str();
  opt->add_option("--max-torso", oa->max_torso, "|torso angle| <= this along the step (rad), (0, 1.5]")
      ->capture_default_str();
  auto fa = std::make_shared<FrontArgs>();
  auto* fr = gait->add_subcommand(
      "front", "work against convergence rate: gaits with delta_zeta_sq <= C, each walked on MuJoCo");
  fr->add_option("--out", fa->o.out_dir, "output directory (front.json, front.png, gaits/)")->required();
  fr->add_option("--postures", fa->o.postures_file, "posture file (default models/gaits/table2_postures.toml)");
  fr->add_option("--scenario", fa->o.scenario, "engine run template (default scenarios/dehghani_perturbed.toml)");
  fr->add_option("--modes", fa->modes, "posture modes, comma-separated: table2, free")->capture_default_str();
  fr->add_option("--points", fa->o.min_points, "feasible points per mode, [2, 100]")->capture_default_str();
  fr->add_option("--c", fa->c_values, "explicit bounds C, comma-separated (instead of the search)");
  fr->add_option("--jobs", fa->o.jobs, "threads, [1, 256]")->capture_default_str();
  fr->add_flag("--no-plot", [fa](std::int64_t) { fa->o.plot = false; }, "skip front.png");
  auto aa = std::make_shared<AnalyzeArgs>();
  auto* an = gait->add_subcommand("analyze", "re-derive every gait quantity from a gait file");
  an->add_option("file", aa->file, "gait file (.json)")->required();
  an->add_flag("--json", aa->json, "machine-readable output on stdout");
  an->add_option("--robot", aa->robot, "analyse on this robot (name or .toml path); default: the gait file's")
      ->check(fivelink::apps::robotValidator());
  an->add_option("--plots", aa->plots, "write CSVs and PNG plots to this directory");
  an->add_option("--panels", aa->panels, "quadrature panels, even, [4, 1e5]")->capture_default_str();
  an->add_option("--simulate", aa->simulate, "hybrid-sim steps to cross-check (0: off)")
      ->capture_default_str();
  an->add_option("--scenario", aa->scenario,
                 "--simulate with the gains of this scenario's [controller.options] (controller.type law40 for a "
                 "time-scale gait, hzd for an HZD gait); default: that type's defaults");
  an->add_option("--option", aa->options,
                 "--simulate gain KEY=VALUE of the controller's [controller.options] (kv, kp for law40; kp, kd, "
                 "epsilon for hzd), after --scenario; repeatable");
  an->add_option("--tol", aa->tol, "relative zeta0 tolerance for steps-to-converge")
      ->capture_default_str();
  return [opt, an, fr, oa, aa, fa]() -> int {
    if (opt->parsed()) return runOptimize(*oa);  // a copy: the robot's mu fills in per call
    if (fr->parsed()) return runFront(*fa);
    if (an->parsed()) return runAnalyze(*aa);
    return 2;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("gait", setupGait);
