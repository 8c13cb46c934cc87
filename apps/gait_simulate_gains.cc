#include "gait_simulate_gains.h"

#include <stdexcept>

#include <fmt/format.h>

#include "config/toml_reader.h"
#include "harness/config/controller_options.h"
#include "harness/config/scenario.h"

namespace fivelink::apps {

SimulateGains simulateGains(const std::string& type, const std::string& scenario,
                            const std::vector<std::string>& options) {
  harness::Scenario s;
  SimulateGains out;
  out.source = type + " defaults";
  if (!scenario.empty()) {
    s = harness::loadScenario(scenario);  // the whole file is checked as `fivelink run` would
    if (s.controller.type != type)
      throw std::invalid_argument(fmt::format(
          "gait analyze --scenario {}: controller.type = \"{}\", but this gait is walked by \"{}\"; give a {} "
          "scenario or set the gains with --option KEY=VALUE",
          scenario, s.controller.type, type, type));
    out.source = "scenario " + scenario;
  } else {
    s.source = "gait analyze --option";
    s.controller.type = type;
  }
  for (const std::string& kv : options) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument(fmt::format("gait analyze --option '{}': write KEY=VALUE (e.g. kp=2)", kv));
    const std::string key = kv.substr(0, eq);
    const toml::table one = config::parseTomlText(fmt::format("{} = {}", key, kv.substr(eq + 1)),
                                                  fmt::format("gait analyze --option '{}'", kv));
    one.for_each([&](const toml::key& k, auto&& v) { s.controller.options.insert_or_assign(k.str(), v); });
    s.controller.option_lines.erase(key);
  }
  if (!options.empty()) out.source += " + --option";
  out.options = harness::resolveControllerOptions(s);
  return out;
}

}  // namespace fivelink::apps
