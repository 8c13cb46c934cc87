// fivelink._core.score(scenario, controller=None, families=[], set={}, out="",
// name="", jobs=2, plot=False, reference=None) -> the card as a dict
// (docs/card.md). A Python controller runs every probe on the calling
// thread (it needs the GIL), so its families run one after another; the
// scenario's own controller runs them over `jobs` threads without the GIL.
#include "py_card.h"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "card/card.h"
#include "py_scenario.h"

namespace fivelink::python {
namespace py = pybind11;

namespace {

/// A Python value as the TOML text of --set (bool before int: True is an int).
std::string tomlText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::str>(v)) return py::module_::import("json").attr("dumps")(v).cast<std::string>();
  throw py::type_error("score: a set value must be a bool, int, float or str");
}

py::object score(const std::string& scenario, const py::object& controller, const std::vector<std::string>& families,
                 const py::dict& sets, const std::string& out, const std::string& name, int jobs, bool plot,
                 const py::object& reference) {
  card::CardOptions o;
  o.scenario = scenario;
  o.families = families;
  for (const auto& [k, v] : sets) o.sets.emplace_back(py::str(k).cast<std::string>(), tomlText(v));
  o.out_dir = out;
  o.controller_label = name;
  o.plot = plot;
  o.controller = controllerSource(controller);
  o.jobs = controller.is_none() ? jobs : 1;
  if (!reference.is_none())
    o.reference = nlohmann::json::parse(py::module_::import("json").attr("dumps")(reference).cast<std::string>());
  nlohmann::json c;
  if (controller.is_none()) {
    py::gil_scoped_release release;
    c = card::scoreCard(o);
  } else {
    c = card::scoreCard(o);
  }
  return py::module_::import("json").attr("loads")(c.dump());
}

}  // namespace

void bindCard(py::module_& m) {
  py::register_exception<card::CardError>(m, "CardError", PyExc_ValueError);
  m.def("score", &score, py::arg("scenario"), py::arg("controller") = py::none(),
        py::arg("families") = std::vector<std::string>{}, py::arg("set") = py::dict(), py::arg("out") = "",
        py::arg("name") = "", py::arg("jobs") = 2, py::arg("plot") = false, py::arg("reference") = py::none(),
        "The robustness card (docs/card.md) of the scenario's controller or of a Python controller: "
        "per family the threshold where the walk stops surviving; returns card.json as a dict.");
}

}  // namespace fivelink::python
