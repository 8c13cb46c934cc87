#include "controllers/dsp_factory.h"

#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::controllers {

std::vector<std::string> dspControllerKinds() {
  return {"smc_tanh", "smc_sgn", "equivalent", "joint_pd"};
}

std::unique_ptr<DspController> makeDspController(const std::string& kind,
                                                 const model::DspModel& estimated,
                                                 const DspControllerConfig& config) {
  if (kind == "smc_tanh" || kind == "smc_sgn") {
    DspSmcGains g = config.smc;
    g.switching = kind == "smc_tanh" ? DspSwitching::kTanh : DspSwitching::kSgn;
    return std::make_unique<DspSlidingModeController>(estimated, g);
  }
  if (kind == "equivalent") {
    return std::make_unique<DspEquivalentController>(estimated, config.smc.bandwidth);
  }
  if (kind == "joint_pd") return std::make_unique<DspJointPdController>(estimated, config.joint_pd);
  throw std::invalid_argument(fmt::format(
      "dsp_factory: unknown DSP controller '{}' (allowed: smc_tanh, smc_sgn, equivalent, "
      "joint_pd)",
      kind));
}

}  // namespace fivelink::controllers
