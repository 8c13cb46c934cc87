// Registration of the built-in controller type dsp (Mu & Wu 2004 double
// support, dsp_harness_controller.h). It declares its [controller.options].
#include <fmt/format.h>

#include "controllers/controller_registry.h"
#include "controllers/dsp/dsp_analytic_loop.h"
#include "controllers/dsp/dsp_factory.h"
#include "controllers/dsp/dsp_harness_controller.h"

namespace fivelink::controllers {
namespace {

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

}  // namespace
}  // namespace fivelink::controllers
