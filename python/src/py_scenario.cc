#include "py_scenario.h"

#include <pybind11/numpy.h>

#include <memory>

#include <fmt/format.h>
#include "config/toml_reader.h"

#include "gait/gait_start.h"
#include "harness/run/controller_factory.h"
#include "py_controller.h"

namespace fivelink::python {
namespace {

toml::array toTomlArray(const py::handle& seq);
toml::table toTomlTable(const py::dict& d);

template <class Sink>
void pushValue(const py::handle& v, const std::string& where, Sink&& sink) {
  if (py::isinstance<py::bool_>(v)) {
    sink(toml::value<bool>(v.cast<bool>()));
  } else if (py::isinstance<py::int_>(v)) {
    sink(toml::value<int64_t>(v.cast<int64_t>()));
  } else if (py::isinstance<py::float_>(v)) {
    sink(toml::value<double>(v.cast<double>()));
  } else if (py::isinstance<py::str>(v)) {
    sink(toml::value<std::string>(v.cast<std::string>()));
  } else if (py::isinstance<py::dict>(v)) {
    sink(toTomlTable(v.cast<py::dict>()));
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v)) {
    sink(toTomlArray(v));
  } else if (py::hasattr(v, "item")) {  // numpy scalars
    pushValue(v.attr("item")(), where, sink);
  } else {
    throw harness::ScenarioError(fmt::format("<dict>: key '{}': a {} is not a TOML value", where,
                                             py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>()));
  }
}

toml::array toTomlArray(const py::handle& seq) {
  toml::array a;
  py::object items = py::isinstance<py::array>(seq) ? seq.attr("tolist")() : py::reinterpret_borrow<py::object>(seq);
  for (const py::handle v : items) pushValue(v, "[]", [&](auto&& x) { a.push_back(std::move(x)); });
  return a;
}

toml::table toTomlTable(const py::dict& d) {
  toml::table t;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k).cast<std::string>();
    pushValue(v, key, [&](auto&& x) { t.insert_or_assign(key, std::move(x)); });
  }
  return t;
}

}  // namespace

harness::Scenario loadScenario(const py::object& scenario) {
  if (py::isinstance<py::dict>(scenario)) {
    toml::table t = toTomlTable(scenario.cast<py::dict>());
    if (!t.contains("name")) t.insert("name", kDictScenarioName);
    return harness::parseScenario(t, "<dict>");
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>();
  return harness::loadScenario(path);
}

harness::ControllerSource controllerSource(const py::object& controller) {
  if (controller.is_none()) return {};
  return [controller](const harness::Scenario& s, const model::FloatingState& initial) {
    harness::ControllerBuild b;
    b.controller = std::make_unique<PyController>(controller);
    b.initial = initial;
    if (const auto gait = harness::scenarioGait(s)) {
      // As law (40) and pd_walk start: on the gait at s = 0, base at rest.
      const std::string refusal = controllers::initialStateRefusal(
          s.initial.theta_where, s.initial.dtheta_where, "a Python controller with initial.gait",
          "on the gait at s = 0", "initial.zeta_scale scales the start's speed; or drop initial.gait to start there");
      if (!refusal.empty()) throw harness::ScenarioError(refusal);
      const model::ChainState x0 = gait::gaitStartState(*gait, s.initial.zeta_scale);
      b.initial.theta = x0.theta;
      b.initial.dtheta = x0.dtheta;
      b.initial.v_W_base.setZero();
    }
    return b;
  };
}

}  // namespace fivelink::python
