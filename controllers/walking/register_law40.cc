// Registration of the built-in controller type law40 (seed 002 law (40)
// walking, walking_harness_controller.h). It declares its [controller.options].
#include <fmt/format.h>

#include "controllers/controller_registry.h"
#include "controllers/walking/gait_fixed_point.h"
#include "controllers/walking/gait_prediction.h"
#include "controllers/walking/time_scale_replay.h"
#include "controllers/walking/walking_harness_controller.h"

namespace fivelink::controllers {
namespace {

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
  // What the gait's analysis on the plant's model predicts, for the audit.
  b.evaluation.add(timeScalePrediction(
      gait::analyzeGait(in.truth, gait.trajectory, {200, gait.mu}, in.initial.stance), gait.mu));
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
