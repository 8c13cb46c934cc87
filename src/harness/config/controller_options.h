#pragma once
/// A scenario's controller as a configuration: the controller type it names
/// (from the controller registry, controllers/controller_registry.h) and its
/// [controller.options] checked against that type's declared keys. Building
/// the controller itself is the run's (harness/run/controller_factory.h).
#include <string>
#include <vector>

#include "config/toml_reader.h"

#include "controllers/controller_registry.h"
#include "harness/config/scenario.h"

namespace fivelink::harness {

/// Every known controller type, in a fixed order (for error messages).
std::vector<std::string> controllerTypes();

/// The registry entry of controller.type; an unknown type throws
/// ScenarioError with the list of types.
const controllers::ControllerType& scenarioControllerType(const Scenario& s);

/// Whether the robot file (plant.robot) actuates the ankles (flat feet).
bool robotHasActuatedAnkles(const std::string& robot);

/// The scenario's [controller.options] checked against the declared keys of
/// controller.type (unknown key, type, range, allowed values: ScenarioError
/// "FILE:LINE: key 'controller.options.k' ..."), with defaults filled in.
/// An unknown controller.type throws the list of types.
controllers::Options resolveControllerOptions(const Scenario& s);

/// scenario.resolved.toml's [controller.options]: every declared key's
/// resolved value (derived defaults that were not given are left out); the
/// scenario's own table when the type is unknown or the options do not
/// pass the check (buildController reports that).
config::Table resolvedControllerOptions(const Scenario& s);

}  // namespace fivelink::harness
