// Registration of the built-in controller type passive (baseline_controllers.h).
#include "controllers/baseline/baseline_controllers.h"
#include "controllers/controller_registry.h"

namespace fivelink::controllers {
namespace {

ControllerBuild buildPassive(const BuildInputs& in) {
  ControllerBuild b;
  b.controller = std::make_unique<PassiveController>(in.initial.stance);
  b.initial = in.initial;
  return b;
}

FIVELINK_REGISTER_CONTROLLER("passive", "zero torque at every joint (a passive collapse)", {}, buildPassive);

}  // namespace
}  // namespace fivelink::controllers
