// Registration of the built-in controller type posture_ct (baseline_controllers.h).
// It declares its [controller.options].
#include "controllers/baseline/baseline_controllers.h"
#include "controllers/controller_registry.h"

namespace fivelink::controllers {
namespace {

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

}  // namespace
}  // namespace fivelink::controllers
