#include "controllers/dsp/dsp_factory.h"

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
    g.load_sharing = config.load_sharing;
    return std::make_unique<DspSlidingModeController>(estimated, g);
  }
  if (kind == "equivalent") {
    return std::make_unique<DspEquivalentController>(estimated, config.smc.bandwidth,
                                                     config.load_sharing);
  }
  if (kind == "joint_pd") {
    DspJointPdGains g = config.joint_pd;
    g.load_sharing = config.load_sharing;
    return std::make_unique<DspJointPdController>(estimated, g);
  }
  throw std::invalid_argument(fmt::format(
      "dsp_factory: unknown DSP controller '{}' (allowed: smc_tanh, smc_sgn, equivalent, "
      "joint_pd)",
      kind));
}

}  // namespace fivelink::controllers
