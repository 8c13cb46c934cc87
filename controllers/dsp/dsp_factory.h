#pragma once
/// Construction of the DSP controllers by name, for scenarios and the CLI.
///   "smc_tanh"   seed 000 (18) with α of (21)
///   "smc_sgn"    seed 000 (17)
///   "equivalent" seed 000 (16) alone (computed torque in p), Λ = smc.bandwidth
///   "joint_pd"   feed-forward + joint PD (dsp_joint_pd.h)
/// config.load_sharing (off by default = the seed's Ĉ⁻ distribution) applies
/// the null-space load sharing of dsp_load_sharing.h to every kind;
/// {enabled = true, zero_lead_ankle = true} is the recommended setting for
/// an engine with real feet (no leading-ankle moment, equal friction ratios).
#include <memory>
#include <string>
#include <vector>

#include "controllers/dsp/dsp_joint_pd.h"
#include "controllers/dsp/dsp_sliding_mode.h"

namespace fivelink::controllers {

struct DspControllerConfig {
  DspSmcGains smc;           ///< switching is overridden by the kind
  DspJointPdGains joint_pd;
  DspLoadSharing load_sharing;  ///< overrides the gains' own setting, for every kind
};

/// Throws std::invalid_argument naming the allowed kinds.
std::unique_ptr<DspController> makeDspController(const std::string& kind,
                                                 const model::DspModel& estimated,
                                                 const DspControllerConfig& config = {});
std::vector<std::string> dspControllerKinds();

}  // namespace fivelink::controllers
