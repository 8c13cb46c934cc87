#pragma once
/// The controller gains `fivelink gait analyze --simulate` walks its hybrid
/// simulation with: the [controller.options] rows the controller type
/// declares (law40 for a time-scale gait, hzd for an HZD gait), filled in
/// from the type's defaults, then a scenario's [controller.options]
/// (--scenario FILE, whose controller.type must be that type), then each
/// --option KEY=VALUE. Every value is checked by the declared row (type,
/// range, unknown key) as a scenario's would be.
#include <string>
#include <vector>

#include "controllers/controller_registry.h"

namespace fivelink::apps {

struct SimulateGains {
  controllers::Options options;  ///< every declared option, resolved
  std::string source;            ///< "law40 defaults", "scenario FILE", "... + --option"
};

/// Throws std::invalid_argument / ScenarioError with one line naming the
/// file or option, the key and the allowed range.
SimulateGains simulateGains(const std::string& type, const std::string& scenario,
                            const std::vector<std::string>& options);

}  // namespace fivelink::apps
