// fivelink._core: the analytic model (Robot), runs of scenarios with the
// harness's or a Python controller, and the Python controller's step cost.
// fivelink/__init__.py wraps it into the public API.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "studies/bench.h"
#include "harness/run/runner.h"
#include "harness/config/scenario.h"
#include "harness/run/session.h"
#include "model/five_link_model.h"
#include "model/impact.h"
#include "model/params.h"
#include "py_card.h"
#include "py_controller.h"
#include "py_doubles.h"
#include "py_gait.h"
#include "py_result.h"
#include "py_scenario.h"
#include "py_session.h"

namespace py = pybind11;
using namespace fivelink;
using model::Vec2;
using model::Vec5;

/// A 5-vector argument: any sequence of 5 numbers; a contiguous float64
/// numpy array or a list or tuple of floats is read directly, without
/// allocation (the per-step path of Python controllers).
struct In5 {
  Vec5 v;
  operator const Vec5&() const { return v; }
};

namespace pybind11::detail {
template <>
struct type_caster<In5> {
  PYBIND11_TYPE_CASTER(In5, const_name("numpy.ndarray[float64[5]]"));
  bool load(handle src, bool) {
    if (fivelink::python::readDoublesFast(src.ptr(), value.v.data(), 5)) return true;
    const auto arr = array_t<double, array::c_style | array::forcecast>::ensure(src);
    if (!arr || arr.size() != 5) return false;
    std::memcpy(value.v.data(), arr.data(), 5 * sizeof(double));
    return true;
  }
};
}  // namespace pybind11::detail

namespace {

/// A 5-vector result: a new float64 array when `out` is None (one
/// allocation; the Eigen caster's copy-then-wrap costs more on the per-step
/// path), else written into `out`, a writeable float64 array of 5, and
/// `out` returned (no allocation).
py::object out5(const Vec5& v, const py::object& out, const char* function) {
  return python::result5(v, out, function);
}

// ---------------------------------------------------------------- model

/// One named robot and the chain rooted at its stance foot (stance foot at
/// the origin, absolute angles of docs/conventions.md).
struct Robot {
  Robot(const std::string& n, model::Leg s) : name(n), stance(s), model(model::namedParams(n)) {}
  const model::ChainModel& chain() const { return model.chain(stance); }
  std::string name;
  model::Leg stance;
  model::FiveLinkModel model;
};

py::array_t<double> vec2(const Vec2& v) {
  py::array_t<double> a(2);
  a.mutable_at(0) = v.x();
  a.mutable_at(1) = v.y();
  return a;
}

py::dict kinematicsDict(const Robot& r, const In5& th) {
  const model::ChainModel& ch = r.chain();
  const model::ChainKinematics k = ch.kinematics(th);
  py::array_t<double> com({5, 2});
  for (int i = 0; i < 5; ++i) {
    com.mutable_at(i, 0) = k.com[i].x();
    com.mutable_at(i, 1) = k.com[i].y();
  }
  py::dict d;
  d["knee_stance"] = vec2(k.knee_stance);
  d["hip"] = vec2(k.hip);
  d["torso_top"] = vec2(k.torso_top);
  d["knee_swing"] = vec2(k.knee_swing);
  d["swing_foot"] = vec2(k.foot_swing);
  d["link_com"] = com;
  d["com"] = vec2(k.com_total);
  return d;
}

py::dict stateDict(const model::FloatingState& s) {
  py::dict d;
  d["stance"] = static_cast<int>(s.stance);
  d["theta"] = py::cast(Vec5(s.theta));
  d["dtheta"] = py::cast(Vec5(s.dtheta));
  d["p_W_base"] = vec2(s.p_W_base);
  d["v_W_base"] = vec2(s.v_W_base);
  return d;
}

py::dict paramsDict(const model::PhysicalParams& p) {
  auto link = [](const model::LinkParams& l) {
    py::dict d;
    d["mass"] = l.mass;
    d["length"] = l.length;
    d["inertia"] = l.inertia;
    d["com"] = l.com;
    return d;
  };
  py::dict d;
  d["name"] = p.name;
  d["torso"] = link(p.torso);
  for (int k = 0; k < 2; ++k) {
    const std::string side = k == 0 ? "left" : "right";
    d[py::str(side + "_thigh")] = link(p.leg[k].thigh);
    d[py::str(side + "_shank")] = link(p.leg[k].shank);
  }
  d["gravity"] = p.gravity;
  d["total_mass"] = p.totalMass();
  return d;
}

void bindModel(py::module_& m) {
  py::class_<Robot>(m, "Robot",
                    "Analytic five-link robot (model::namedParams). Chain rooted at the stance "
                    "foot, which sits at the origin; absolute link angles (docs/conventions.md), "
                    "numpy arrays in and out.")
      .def(py::init([](const std::string& name, const py::object& stance) {
             return Robot(name, python::legFrom(stance, "stance"));
           }),
           py::arg("name"), py::arg("stance") = "left")
      .def_readonly("name", &Robot::name)
      .def_property_readonly("stance", [](const Robot& r) { return static_cast<int>(r.stance); })
      .def_property_readonly("params", [](const Robot& r) { return paramsDict(r.model.params()); })
      .def_property_readonly("total_mass", [](const Robot& r) { return r.chain().totalMass(); })
      .def(
          "mass_matrix", [](const Robot& r, const In5& th) { return r.chain().massMatrix(th); },
          py::arg("theta"), "D(theta), 5 x 5, kg m^2 (seed 000 (A1))")
      .def(
          "coriolis",
          [](const Robot& r, const In5& th, const In5& dth, const py::object& out) {
            return out5(r.chain().coriolis(th, dth), out, "coriolis");
          },
          py::arg("theta"), py::arg("dtheta"), py::arg("out") = py::none(), "C(theta, dtheta) dtheta, N m (A2)")
      .def(
          "coriolis_matrix",
          [](const Robot& r, const In5& th, const In5& dth) { return r.chain().coriolisMatrix(th, dth); },
          py::arg("theta"), py::arg("dtheta"), "C(theta, dtheta), 5 x 5")
      .def(
          "gravity",
          [](const Robot& r, const In5& th, const py::object& out) {
            return out5(r.chain().gravityVector(th), out, "gravity");
          },
          py::arg("theta"), py::arg("out") = py::none(), "G(theta), N m (A3, sign per docs/conventions.md)")
      .def(
          "bias",
          [](const Robot& r, const In5& th, const In5& dth, const py::object& out) {
            const model::ChainModel& ch = r.chain();
            return out5(ch.coriolis(th, dth) + ch.gravityVector(th), out, "bias");
          },
          py::arg("theta"), py::arg("dtheta"), py::arg("out") = py::none(),
          "C(theta, dtheta) dtheta + G(theta), N m: D theta_ddot + bias = tau_gen")
      .def(
          "inverse_dynamics",
          [](const Robot& r, const In5& th, const In5& dth, const In5& ddth, const py::object& out) {
            const model::ChainModel& ch = r.chain();
            return out5(ch.massMatrix(th) * ddth.v + ch.coriolis(th, dth) + ch.gravityVector(th), out,
                        "inverse_dynamics");
          },
          py::arg("theta"), py::arg("dtheta"), py::arg("ddtheta"), py::arg("out") = py::none(),
          "tau_gen = D(theta) ddtheta + C dtheta + G, N m (generalised forces on absolute angles); "
          "with out (a float64 array of 5), written there and out returned, without allocation")
      .def(
          "forward_dynamics",
          [](const Robot& r, const In5& th, const In5& dth, const In5& tau, const py::object& out) {
            return out5(r.chain().forwardDynamics(th, dth, tau), out, "forward_dynamics");
          },
          py::arg("theta"), py::arg("dtheta"), py::arg("tau_gen"), py::arg("out") = py::none(), "theta_ddot = D^-1 (tau_gen - C dtheta - G)")
      .def(
          "kinetic_energy",
          [](const Robot& r, const In5& th, const In5& dth) { return r.chain().kineticEnergy(th, dth); },
          py::arg("theta"), py::arg("dtheta"), "J")
      .def(
          "potential_energy", [](const Robot& r, const In5& th) { return r.chain().potentialEnergy(th); },
          py::arg("theta"), "J, from the stance foot height")
      .def(
          "zeta", [](const Robot& r, const In5& th, const In5& dth) { return r.chain().zeta(th, dth); },
          py::arg("theta"), py::arg("dtheta"),
          "angular momentum about the stance foot, kg m^2/s, + forward")
      .def(
          "com", [](const Robot& r, const In5& th) { return vec2(r.chain().com(th)); }, py::arg("theta"),
          "total COM (x, y), m")
      .def(
          "com_jacobian", [](const Robot& r, const In5& th) { return r.chain().comJacobian(th); },
          py::arg("theta"), "2 x 5")
      .def(
          "hip", [](const Robot& r, const In5& th) { return vec2(r.chain().hip(th)); }, py::arg("theta"),
          "hip (x, y), m")
      .def(
          "swing_foot", [](const Robot& r, const In5& th) { return vec2(r.chain().swingFoot(th)); },
          py::arg("theta"), "swing foot (x, y), m")
      .def(
          "swing_foot_jacobian", [](const Robot& r, const In5& th) { return r.chain().swingFootJacobian(th); },
          py::arg("theta"), "2 x 5")
      .def("kinematics", &kinematicsDict, py::arg("theta"),
           "dict of knee_stance, hip, torso_top, knee_swing, swing_foot, com (m) and link_com (5 x 2)")
      .def(
          "impact",
          [](const Robot& r, const In5& th, const In5& dth) {
            model::FloatingState pre;
            pre.stance = r.stance;
            pre.theta = th.v;
            pre.dtheta = dth.v;
            const model::ImpactResult out = model::rigidImpact(pre, r.model);
            py::dict d = stateDict(out.post);
            d["impulse"] = vec2(out.impulse);
            return d;
          },
          py::arg("theta"), py::arg("dtheta"),
          "rigid plastic impact of the swing foot then relabelling (model/impact.h), stance foot "
          "at the origin at rest: dict of the post-impact stance, theta, dtheta, p_W_base, "
          "v_W_base (the new base foot) and impulse (N s)")
      .def(
          "relabel",
          [](const Robot& r, const In5& th, const In5& dth) {
            model::FloatingState s;
            s.stance = r.stance;
            s.theta = th.v;
            s.dtheta = dth.v;
            return stateDict(model::relabel(s, r.model));
          },
          py::arg("theta"), py::arg("dtheta"), "leg relabelling only (no velocity jump)");

  m.def("joint_torque_map", &model::jointTorqueMap,
        "S (5 x 5): tau_gen = S tau_joint; joint order stance ankle, stance knee, stance hip, "
        "swing hip, swing knee");
  m.def("robot_names", &model::namedParamsList);
}

// ---------------------------------------------------------------- runs

py::dict run(const py::object& scenario_arg, const py::object& controller, const std::string& out, bool plots,
             bool render, bool trace) {
  const harness::Scenario scenario = python::loadScenario(scenario_arg);
  harness::RunOptions o;
  o.out_dir = out;
  o.plots = plots;
  o.render = render;
  o.quiet = true;
  o.record_trace = trace;
  o.controller = python::controllerSource(controller);
  std::vector<harness::TraceColumn> columns;
  std::vector<double> data;
  o.on_finished = [&](const harness::Session& s) {
    if (const harness::TraceRecorder* t = s.trace()) {
      columns = t->columns();
      data = t->data();
    }
  };
  harness::RunResult r;
  if (controller.is_none()) {
    py::gil_scoped_release release;  // C++ controllers only: other Python threads may run
    r = harness::runScenario(scenario, o);
  } else {
    r = harness::runScenario(scenario, o);  // the Python controller runs on this thread
  }
  return python::resultDict(r, columns, data);
}

py::dict benchStep(const py::object& scenario_arg, const py::object& controller, int batches, int steps) {
  const harness::Scenario scenario = python::loadScenario(scenario_arg);
  const harness::StepCost c = harness::timeSessionSteps(scenario, python::controllerSource(controller), batches, steps);
  py::dict d;
  d["scenario"] = scenario.name;
  d["bare_step_ns"] = c.bare_step_ns;
  d["harness_step_ns"] = c.harness_step_ns;
  d["ratio"] = c.ratio;
  d["batches"] = c.batches;
  d["steps_per_batch"] = c.steps_per_batch;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "fivelink C++ core: analytic model, scenario runs, Python controllers";
  py::register_exception<harness::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  python::bindObservationClass(m);
  bindModel(m);
  python::bindGait(m);
  python::bindSession(m);
  python::bindCard(m);
  m.attr("DICT_SCENARIO_NAME") = python::kDictScenarioName;
  m.def("run", &run, py::arg("scenario"), py::arg("controller") = py::none(), py::arg("out") = "",
        py::arg("plots") = false, py::arg("render") = false, py::arg("trace") = true);
  m.def("bench_step", &benchStep, py::arg("scenario"), py::arg("controller") = py::none(),
        py::arg("batches") = 21, py::arg("steps") = 200);
}
