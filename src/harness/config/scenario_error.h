#pragma once
/// A scenario-file mistake is the input-file error of the reader below every
/// layer (config/config_error.h): one type, so that a robot file, posture
/// file or reader error met while a scenario is set up is a scenario error too.
#include "config/config_error.h"

namespace fivelink::harness {

using ScenarioError = config::ConfigError;

}  // namespace fivelink::harness
