// Registrations of the built-in controller types: passive, posture_ct (both
// in baseline_controllers.h), dsp (Mu & Wu 2004 double support,
// dsp_harness_controller.h) and law40 (seed 002 law (40) walking,
// walking_harness_controller.h). Each declares its [controller.options].
#include <fmt/format.h>

#include "controllers/baseline_controllers.h"
#include "controllers/controller_registry.h"
#include "controllers/dsp_analytic_loop.h"
#include "controllers/dsp_factory.h"
#include "controllers/dsp_harness_controller.h"
#include "controllers/gait_fixed_point.h"
#include "controllers/time_scale_replay.h"
#include "controllers/walking_harness_controller.h"

namespace fivelink::controllers {
namespace {

// ---------------------------------------------------------------- passive

ControllerBuild buildPassive(const BuildInputs& in) {
  ControllerBuild b;
  b.controller = std::make_unique<PassiveController>(in.initial.stance);
  b.initial = in.initial;
  return b;
}

FIVELINK_REGISTER_CONTROLLER("passive", "zero torque at every joint (a passive collapse)", {}, buildPassive);

// ---------------------------------------------------------------- posture_ct

std::vector<OptionKey> postureOptions() {
  const PostureGains g;
  return {
      numberOption("kp", g.kp, 0.0, 1e6, "1/s^2", "computed-torque stiffness K_p", true),
      numberOption("kd", g.kd, 0.0, 1e4, "1/s", "computed-torque damping K_d"),
      numbersOption("theta_desired", {}, 5, -10.0, 10.0, "rad", "the posture θ_d to hold (absolute link angles)",
                    "initial.theta"),
      boolOption("ankle_torque", false,
                 "use the stance ankle (robots with actuated ankles only; else the ankle stays passive)"),
  };
}

ControllerBuild buildPostureCt(const BuildInputs& in) {
  const Options& o = in.options;
  PostureGains g;
  g.kp = o.number("kp");
  g.kd = o.number("kd");
  model::Vec5 theta_d = in.initial.theta;
  if (o.given("theta_desired"))
    for (int i = 0; i < 5; ++i) theta_d(i) = o.numbers("theta_desired")[i];
  // A pinned-chain computed torque asks the leading ankle for the whole
  // robot's gravity moment, which a 15 cm foot cannot transmit (it tips);
  // by default the ankle is left passive and the rear-foot contact carries it.
  const bool ankle = o.boolean("ankle_torque") && in.actuated_ankles;
  ControllerBuild b;
  b.controller = std::make_unique<PostureComputedTorque>(in.believed, in.initial.stance, theta_d, g, ankle);
  b.initial = in.initial;
  return b;
}

FIVELINK_REGISTER_CONTROLLER("posture_ct",
                             "joint-space computed torque holding a posture (seed 000 (2a) without λ)",
                             postureOptions(), buildPostureCt);

// ---------------------------------------------------------------- dsp

std::vector<OptionKey> dspOptions() {
  const DspControllerConfig cfg;
  return {
      stringOption("kind", "smc_tanh", dspControllerKinds(), "control law (dsp_factory.h)"),
      stringOption("reference", "step", {"step", "regulation", "hold"}, "hip/torso reference p_d(t)"),
      boolOption("load_sharing", false, "distribute the ankle torques between the feet (seed 000 §IV)"),
      boolOption("zero_lead_ankle", false, "load sharing: zero the leading ankle torque"),
      numberOption("min_share", cfg.load_sharing.min_share, 0.0, 0.49, "(fraction)",
                   "load sharing: minimum share β_min of either foot"),
      numberOption("bandwidth", cfg.smc.bandwidth(0), 0.0, 1e3, "1/s", "Λ of the sliding surface (all three)",
                   true),
      numbersOption("epsilon", {cfg.smc.epsilon(0), cfg.smc.epsilon(1), cfg.smc.epsilon(2)}, 3, 1e-6, 1e3,
                    "m/s, m/s, rad/s", "boundary-layer widths ε of the tanh/sgn switching"),
      boolOption("integral_surface", cfg.smc.integral_surface, "add the integral term to the sliding surface"),
      numbersOption("hold_p", {-0.15, 0.55, 0.0}, 3, -2.0, 2.0, "m, m, rad",
                    "hold reference: hip position and torso angle p_d"),
      numberOption("foot_offset", -0.30, -1.2, -0.05, "m", "hold reference: rear-foot offset L"),
  };
}

// Mu & Wu 2004 double-support controllers on the plant: chain base = leading foot.
ControllerBuild buildDsp(const BuildInputs& in) {
  const Options& o = in.options;
  const std::string kind = o.string("kind");
  const std::string ref_name = o.string("reference");
  DspControllerConfig cfg;
  cfg.load_sharing.enabled = o.boolean("load_sharing");
  cfg.load_sharing.zero_lead_ankle = o.boolean("zero_lead_ankle");
  cfg.load_sharing.min_share = o.number("min_share");
  cfg.smc.bandwidth = model::Vec3::Constant(o.number("bandwidth"));
  const std::vector<double>& eps = o.numbers("epsilon");
  cfg.smc.epsilon = model::Vec3(eps[0], eps[1], eps[2]);
  cfg.smc.integral_surface = o.boolean("integral_surface");
  std::unique_ptr<gait::DspReference> ref;
  if (ref_name == "hold") {
    const std::vector<double>& hip = o.numbers("hold_p");
    ref = std::make_unique<DspHoldReference>(model::Vec3(hip[0], hip[1], hip[2]), o.number("foot_offset"),
                                             in.duration);
  } else {
    ref = gait::makeDspReference(ref_name);
  }
  if (in.duration > ref->duration() + 1e-9)
    throw BuildError(fmt::format("{} = {} s exceeds the '{}' reference's {} s", in.duration_where, in.duration,
                                 ref_name, ref->duration()));
  // Start on the reference, on the TRUE robot geometry (unscaled).
  const model::Leg lead = in.initial.stance;
  const model::DspModel true_dsp(in.robot_nominal.chain(lead), ref->footOffset());
  const model::ChainState x0 = initialDspState(true_dsp, *ref);
  ControllerBuild b;
  startOnOwnState(b, in, x0, "dsp", "on its reference p_d(0) in double support",
                  "controller.options.reference and hold_p set where it starts");
  b.controller = std::make_unique<DspHarnessController>(in.believed, lead, std::move(ref), kind, cfg);
  return b;
}

FIVELINK_REGISTER_CONTROLLER("dsp", "Mu & Wu 2004 double-support controllers (chain base = leading foot)",
                             dspOptions(), buildDsp);

// ---------------------------------------------------------------- law40

// ζ0* of the periodic orbit on the TRUE model (the Poincaré map's fixed point): the gait
// file's Poincaré prediction when it records one, else ζ at the start of the
// gait with ṡ0* from the file.
double predictedZeta0(const gait::GaitFile& gait, const model::FiveLinkModel& truth, model::Leg stance0) {
  if (gait.record.contains("predicted") && gait.record["predicted"].contains("zeta0_star"))
    return gait.record["predicted"]["zeta0_star"].get<double>();
  const gait::TrajectoryPoint d0 = gait.trajectory.eval(0.0);
  return (truth.chain(stance0).massMatrix(d0.q) * d0.dq).sum() * gait.sdot0;
}

std::vector<OptionKey> law40Options() {
  const WalkingOptions w;
  return {
      numberOption("kv", w.gains.kv, 0.0, 1e4, "1/s", "eq. (37) gain k_v", true),
      numberOption("kp", w.gains.kp, 0.0, 1e6, "1/s^2", "eq. (37) gain k_p", true),
      numberOption("arm_s", w.arm_s, 0.05, 0.95, "(s fraction)", "a touchdown is accepted once s > arm_s"),
      stringOption("late_touchdown", "quadratic", {"quadratic", "quintic"},
                   "q_d(s) past s = 1: its quadratic Taylor series at 1, or the extrapolated quintic"),
      integerOption("analytic_steps", 0, 0, 1000, "steps of the analytic hybrid replay from the same start"),
  };
}

// Seed 002 law (40) walking on the time-scale gait.
ControllerBuild buildLaw40(const BuildInputs& in) {
  const Options& o = in.options;
  WalkingOptions w;
  w.gains.kv = o.number("kv");
  w.gains.kp = o.number("kp");
  w.arm_s = o.number("arm_s");
  // q_d past s = 1 when the foot lands late (walking_harness_controller.h).
  w.past_end = o.string("late_touchdown") == "quintic" ? PastEnd::kQuintic : PastEnd::kQuadratic;
  const int analytic_steps = static_cast<int>(o.integer("analytic_steps"));
  w.zeta_scale = in.gait_start.zeta_scale;
  if (!in.gait_start.gait)
    throw BuildError(fmt::format("{}: controller.type = \"law40\" needs initial.gait (a gait JSON file)",
                                 in.source));
  const gait::GaitFile& gait = *in.gait_start.gait;
  auto c = std::make_unique<WalkingHarnessController>(in.believed, gait, in.initial.stance, w);
  ControllerBuild b;
  const model::ChainState x0 = c->initialState();
  startOnOwnState(b, in, x0, "law40", "on its gait at s = 0 (initial.gait)",
                  "initial.zeta_scale scales the start's speed; a disturbance perturbs the walk");
  b.evaluation.add(GaitFixedPoint{predictedZeta0(gait, in.truth, in.initial.stance)});
  if (analytic_steps > 0) {
    TimeScaleReplay r;
    r.tracker = std::make_shared<TimeScaleTracker>(in.believed, gait.trajectory, w.gains, w.past_end);
    r.x0 = x0;
    r.stance0 = in.initial.stance;
    r.phase0 = c->initialPhase();
    r.steps = analytic_steps;
    b.evaluation.add(std::move(r));
  }
  b.controller = std::move(c);
  return b;
}

FIVELINK_REGISTER_CONTROLLER("law40", "seed 002 law (40): time-scale tracking of a gait, walking",
                             law40Options(), buildLaw40);

}  // namespace
}  // namespace fivelink::controllers
