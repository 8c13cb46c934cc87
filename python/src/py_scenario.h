#pragma once
/// Scenarios and controllers as the Python module receives them: a scenario
/// is a path (str or os.PathLike) or a dict of the TOML's keys; a controller
/// is None (the scenario's own) or a Python object (py_controller.h).
#include <pybind11/pybind11.h>

#include <string>

#include "harness/config/scenario.h"
#include "harness/run/session.h"

namespace fivelink::python {

namespace py = pybind11;

/// The name a dict scenario gets when it has no `name` key.
inline constexpr const char* kDictScenarioName = "python_scenario";

/// Parses a dict (through the same parser as a file: a bad key throws the
/// parser's one-line ScenarioError, FILE = "<dict>") or loads a file.
harness::Scenario loadScenario(const py::object& scenario);

/// Builds the Python controller (None: empty = the scenario's own). With
/// initial.gait set, the run starts on the gait exactly as a built-in walking
/// controller's does (gait/gait_start.h); otherwise from [initial].
harness::ControllerSource controllerSource(const py::object& controller);

}  // namespace fivelink::python
