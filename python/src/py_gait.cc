// fivelink._core.Gait: a gait file (models/gaits/*.json) read by the
// harness's own gait-file reader (gait/gait_file.h), its time-scale
// trajectory q_d(s) (seed 002 eq. (34)) and the start state every walking
// run takes on it (gait/gait_start.h).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "gait/gait_file.h"
#include "gait/gait_start.h"
#include "harness/config/file_paths.h"
#include "py_gait.h"

namespace fivelink::python {

namespace py = pybind11;

namespace {

struct PyGait {
  std::string path;
  gait::GaitFile file;
};

PyGait loadGait(const py::object& path_arg) {
  const std::string written = py::str(py::module_::import("os").attr("fspath")(path_arg)).cast<std::string>();
  // The scenario files' rule: as written (here: from the working folder), then under the data root.
  const harness::FileLookup f = harness::findFile(written, "./<python>");
  if (!f.found())
    throw std::invalid_argument(fmt::format("gait file '{}' does not exist (tried {})", written, f.triedList()));
  return PyGait{f.path, gait::loadGaitFile(f.path)};
}

/// Rows of q_d, q_d' or q_d'' (which = 0, 1, 2) at each s: (5,) for a
/// number, (n, 5) for a sequence of n.
py::array_t<double> evaluate(const PyGait& g, const py::object& s_arg, int which) {
  auto pick = [&](double s) {
    const gait::TrajectoryPoint p = g.file.trajectory.eval(s);
    return which == 0 ? p.q : which == 1 ? p.dq : p.ddq;
  };
  if (py::isinstance<py::float_>(s_arg) || py::isinstance<py::int_>(s_arg) ||
      (py::isinstance<py::array>(s_arg) && py::reinterpret_borrow<py::array>(s_arg).ndim() == 0)) {
    const model::Vec5 v = pick(s_arg.cast<double>());
    return py::array_t<double>(5, v.data());
  }
  const auto s = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(s_arg);
  if (!s || s.ndim() != 1)
    throw py::type_error(fmt::format("s must be a number or a 1-D sequence of numbers, got {}",
                                     py::repr(s_arg).cast<std::string>()));
  py::array_t<double> out({s.shape(0), static_cast<py::ssize_t>(5)});
  for (py::ssize_t i = 0; i < s.shape(0); ++i) {
    const model::Vec5 v = pick(s.at(i));
    for (int k = 0; k < 5; ++k) out.mutable_at(i, k) = v(k);
  }
  return out;
}

}  // namespace

void bindGait(py::module_& m) {
  py::class_<PyGait>(m, "Gait")
      .def(py::init(&loadGait), py::arg("path"))
      .def_readonly("path", &PyGait::path, "the gait file, absolute")
      .def_property_readonly("robot", [](const PyGait& g) { return g.file.robot.name; },
                             "the name of the robot the gait was designed for")
      .def_property_readonly("robot_file", [](const PyGait& g) { return g.file.robot.file; },
                             "the robot file it was designed from (empty for an older gait naming a built-in)")
      .def_property_readonly("robot_hash", [](const PyGait& g) { return g.file.robot.hash; },
                             "the hash of that robot file's model values when designed (docs/robots.md)")
      .def_property_readonly("stance", [](const PyGait& g) { return static_cast<int>(g.file.stance); },
                             "the chain the gait was designed on: 0 left, 1 right")
      .def_property_readonly("step_length", [](const PyGait& g) { return g.file.step_length; }, "m")
      .def_property_readonly("mu", [](const PyGait& g) { return g.file.mu; }, "static friction it was designed for")
      .def_property_readonly("sdot0", [](const PyGait& g) { return g.file.sdot0; }, "ds/dt at s = 0, 1/s")
      .def_property_readonly("coefficients", [](const PyGait& g) { return gait::Coeffs(g.file.trajectory.coeffs()); },
                             "5 x 6: q_d,i(s) = sum_k a_ik s^k, rad")
      .def("q", [](const PyGait& g, const py::object& s) { return evaluate(g, s, 0); }, py::arg("s"),
           "q_d(s), rad (absolute angles, stance shank .. swing shank)")
      .def("dq_ds", [](const PyGait& g, const py::object& s) { return evaluate(g, s, 1); }, py::arg("s"),
           "dq_d/ds (s), rad per unit s")
      .def("ddq_ds2", [](const PyGait& g, const py::object& s) { return evaluate(g, s, 2); }, py::arg("s"),
           "d2q_d/ds2 (s), rad per unit s^2")
      .def(
          "start_state",
          [](const PyGait& g, double zeta_scale) {
            if (!(std::isfinite(zeta_scale) && zeta_scale > 0.0))
              throw py::value_error(fmt::format("zeta_scale = {} must be a finite number > 0", zeta_scale));
            const model::ChainState x = gait::gaitStartState(g.file, zeta_scale);
            return py::make_tuple(py::array_t<double>(5, x.theta.data()), py::array_t<double>(5, x.dtheta.data()));
          },
          py::arg("zeta_scale") = 1.0,
          "(theta, dtheta) at s = 0: q_d(0), q_d'(0) sdot0 zeta_scale (the harness's start on the gait)");
}

}  // namespace fivelink::python
