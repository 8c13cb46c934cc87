#include "harness/controller_factory.h"

#include <map>

#include <fmt/format.h>

#include "controllers/baseline_controllers.h"
#include "controllers/dsp_analytic_loop.h"
#include "controllers/dsp_factory.h"
#include "controllers/dsp_harness_controller.h"
#include "controllers/walking_harness_controller.h"
#include "gait/gait_file.h"

namespace fivelink::harness {
namespace {

ControllerBuild buildPassive(BuildContext& ctx) {
  return {.controller = std::make_unique<controllers::PassiveController>(ctx.initial.stance), .initial = ctx.initial};
}

ControllerBuild buildPostureCt(BuildContext& ctx) {
  controllers::PostureGains g;
  g.kp = ctx.options.number("kp", g.kp, 0.0, 1e6, "1/s^2", true);
  g.kd = ctx.options.number("kd", g.kd, 0.0, 1e4, "1/s");
  std::vector<double> td(ctx.initial.theta.data(), ctx.initial.theta.data() + 5);
  td = ctx.options.numbers("theta_desired", td, 5, -10.0, 10.0, "rad");
  // A pinned-chain computed torque asks the leading ankle for the whole
  // robot's gravity moment, which a 15 cm foot cannot transmit (it tips);
  // by default the ankle is left passive and the rear-foot contact carries it.
  const bool ankle = ctx.options.boolean("ankle_torque", false) && ctx.plant.hasAnkles();
  model::Vec5 theta_d;
  for (int i = 0; i < 5; ++i) theta_d(i) = td[i];
  return {.controller = std::make_unique<controllers::PostureComputedTorque>(ctx.believed, ctx.initial.stance,
                                                                          theta_d, g, ankle),
          .initial = ctx.initial};
}

// Mu & Wu 2004 double-support controllers on the plant: chain base = leading foot.
ControllerBuild buildDsp(BuildContext& ctx) {
  auto& o = ctx.options;
  const std::string kind = o.string("kind", "smc_tanh", controllers::dspControllerKinds());
  const std::string ref_name = o.string("reference", "step", {"step", "regulation", "hold"});
  controllers::DspControllerConfig cfg;
  cfg.load_sharing.enabled = o.boolean("load_sharing", false);
  cfg.load_sharing.zero_lead_ankle = o.boolean("zero_lead_ankle", false);
  cfg.load_sharing.min_share = o.number("min_share", cfg.load_sharing.min_share, 0.0, 0.49, "(fraction)");
  const double bw = o.number("bandwidth", cfg.smc.bandwidth(0), 0.0, 1e3, "1/s", true);
  cfg.smc.bandwidth = model::Vec3::Constant(bw);
  const std::vector<double> eps = o.numbers("epsilon", {cfg.smc.epsilon(0), cfg.smc.epsilon(1), cfg.smc.epsilon(2)},
                                            3, 1e-6, 1e3, "m/s, m/s, rad/s");
  cfg.smc.epsilon = model::Vec3(eps[0], eps[1], eps[2]);
  cfg.smc.integral_surface = o.boolean("integral_surface", cfg.smc.integral_surface);
  std::unique_ptr<gait::DspReference> ref;
  if (ref_name == "hold") {
    const std::vector<double> hip = o.numbers("hold_p", {-0.15, 0.55, 0.0}, 3, -2.0, 2.0, "m, m, rad");
    const double L = o.number("foot_offset", -0.30, -1.2, -0.05, "m");
    ref = std::make_unique<controllers::DspHoldReference>(model::Vec3(hip[0], hip[1], hip[2]), L,
                                                          ctx.scenario.stop.duration);
  } else {
    ref = gait::makeDspReference(ref_name);
  }
  if (ctx.scenario.stop.duration > ref->duration() + 1e-9)
    throw ScenarioError(fmt::format("{} = {} s exceeds the '{}' reference's {} s",
                                    ctx.scenario.stop.duration_where, ctx.scenario.stop.duration, ref_name,
                                    ref->duration()));
  // Start on the reference, on the TRUE plant geometry.
  const model::FiveLinkModel truth(model::namedParams(ctx.scenario.plant.params));  // unscaled geometry
  const model::Leg lead = ctx.initial.stance;
  const model::DspModel true_dsp(truth.chain(lead), ref->footOffset());
  const model::ChainState x0 = controllers::initialDspState(true_dsp, *ref);
  ControllerBuild b;
  b.initial = ctx.initial;
  b.initial.theta = x0.theta;
  b.initial.dtheta = x0.dtheta;
  b.initial.v_W_base.setZero();
  b.controller = std::make_unique<controllers::DspHarnessController>(ctx.believed, lead, std::move(ref),
                                                                     kind, cfg);
  return b;
}

// ζ0* of the periodic orbit on the TRUE model (the Poincaré map's fixed point): the gait
// file's Poincaré prediction when it records one, else ζ at the start of the
// gait with ṡ0* from the file.
double predictedZeta0(const gait::GaitFile& gait, const model::FiveLinkModel& truth, model::Leg stance0) {
  if (gait.record.contains("predicted") && gait.record["predicted"].contains("zeta0_star"))
    return gait.record["predicted"]["zeta0_star"].get<double>();
  const gait::TrajectoryPoint d0 = gait.trajectory.eval(0.0);
  return (truth.chain(stance0).massMatrix(d0.q) * d0.dq).sum() * gait.sdot0;
}

// Seed 002 law (40) walking on the time-scale gait.
ControllerBuild buildLaw40(BuildContext& ctx) {
  auto& o = ctx.options;
  controllers::WalkingOptions w;
  w.gains.kv = o.number("kv", w.gains.kv, 0.0, 1e4, "1/s", true);
  w.gains.kp = o.number("kp", w.gains.kp, 0.0, 1e6, "1/s^2", true);
  w.arm_s = o.number("arm_s", w.arm_s, 0.05, 0.95, "(s fraction)");
  // q_d past s = 1 when the foot lands late (walking_harness_controller.h).
  w.past_end = o.string("late_touchdown", "quadratic", {"quadratic", "quintic"}) == "quintic"
                   ? controllers::PastEnd::kQuintic
                   : controllers::PastEnd::kQuadratic;
  const int analytic_steps = o.integer("analytic_steps", 0, 0, 1000);
  w.zeta_scale = ctx.scenario.initial.zeta_scale;
  if (ctx.scenario.initial.gait.empty())
    throw ScenarioError(fmt::format("{}: controller.type = \"law40\" needs initial.gait (a gait JSON file)",
                                    ctx.scenario.source));
  const gait::GaitFile gait = gait::loadGaitFile(ctx.scenario.initial.gait);
  auto c = std::make_unique<controllers::WalkingHarnessController>(ctx.believed, gait, ctx.initial.stance, w);
  ControllerBuild b;
  b.initial = ctx.initial;
  const model::ChainState x0 = c->initialState();
  b.initial.theta = x0.theta;
  b.initial.dtheta = x0.dtheta;
  b.initial.v_W_base.setZero();
  b.zeta0_predicted = predictedZeta0(gait, ctx.truth, ctx.initial.stance);
  if (analytic_steps > 0) {
    ReplaySpec r;
    r.tracker = std::make_shared<controllers::TimeScaleTracker>(ctx.believed, gait.trajectory, w.gains, w.past_end);
    r.x0 = x0;
    r.stance0 = ctx.initial.stance;
    r.phase0 = c->initialPhase();
    r.steps = analytic_steps;
    b.replay = r;
  }
  b.controller = std::move(c);
  return b;
}

const std::map<std::string, ControllerBuilder>& builders() {
  static const std::map<std::string, ControllerBuilder> table{
      {"passive", buildPassive},
      {"dsp", buildDsp},
      {"law40", buildLaw40},
      {"posture_ct", buildPostureCt},
  };
  return table;
}

}  // namespace

std::vector<std::string> controllerTypes() {
  std::vector<std::string> out;
  for (const auto& [k, v] : builders()) out.push_back(k);
  return out;
}

ControllerBuild buildController(const Scenario& s, const engine::Plant& plant,
                                const model::FloatingState& initial) {
  const auto it = builders().find(s.controller.type);
  if (it == builders().end()) {
    throw ScenarioError(fmt::format("{} = \"{}\" is not one of: {}", s.controller.type_where,
                                    s.controller.type, fmt::join(controllerTypes(), ", ")));
  }
  const model::FiveLinkModel believed(
      model::applyMismatch(model::namedParams(s.controller.believed_params), s.controller.mismatch));
  TomlReader options(s.controller.options, s.source, "controller.options.", s.controller.option_lines);
  const model::FiveLinkModel truth(model::applyMismatch(model::namedParams(s.plant.params), s.plant.scale));
  BuildContext ctx{s, plant, believed, truth, initial, options};
  ControllerBuild build = it->second(ctx);
  options.finish();
  return build;
}

}  // namespace fivelink::harness
