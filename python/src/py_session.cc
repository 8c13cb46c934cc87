// fivelink._core.Session: one run stepped from Python, on the harness's own
// loop (harness::Session::step: the same plant, disturbances, touchdown
// handling, evaluators and stop rules as fivelink.run), finished by the same
// post-run phases (harness::finishRun).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "engine/plant_physics.h"
#include "harness/run/runner.h"
#include "harness/sweep/sweep_spec.h"
#include "py_controller.h"
#include "py_result.h"
#include "py_scenario.h"
#include "py_session.h"

namespace fivelink::python {
namespace {

using Clock = std::chrono::steady_clock;

/// The largest value of a disturbance's `seed` key (disturbance_spec.cc).
constexpr uint64_t kSeedMax = 2147483647;

/// A copy of `base` whose seeded disturbances (every entry with a `seed`
/// key) take seeds derived from `seed` as a sweep derives its runs' seeds
/// (runSeed(seed, entry index)), so one seed gives one reproducible run.
harness::Scenario seeded(const harness::Scenario& base, uint64_t seed) {
  harness::Scenario s = base;
  int64_t entry = 0;  // the index among the file's [[disturbance]] entries
  for (harness::DisturbanceSpec& d : s.disturbances) {
    if (d.name == harness::kPlantStepEntry) continue;  // [plant.step], not an entry of the file
    if (d.has("seed")) d.values["seed"] = static_cast<int64_t>(harness::runSeed(seed, entry) % (kSeedMax + 1));
    ++entry;
  }
  return s;
}

model::Vec5 torquesFrom(const py::handle& tau) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(tau);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(fmt::format("Session.step(tau): tau must be 5 joint torques (N m), got {}",
                                     py::repr(tau).cast<std::string>()));
  }
  if (a.ndim() != 1 || a.size() != 5)
    throw py::value_error(fmt::format(
        "Session.step(tau): tau must be a 1-D sequence of 5 joint torques (N m), got shape {}",
        py::repr(py::tuple(a.attr("shape"))).cast<std::string>()));
  model::Vec5 v;
  std::memcpy(v.data(), a.data(), 5 * sizeof(double));
  if (!v.allFinite())
    throw py::value_error(fmt::format("Session.step(tau): tau must be finite, got {}",
                                      py::repr(tau).cast<std::string>()));
  return v;
}

py::array_t<double> arrayOf(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

std::vector<double> vectorOf(const py::dict& d, const char* key) {
  if (!d.contains(key)) throw py::key_error(fmt::format("Session.set_state: the state has no '{}'", key));
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d[key]);
  if (!a) throw py::type_error(fmt::format("Session.set_state: '{}' must be numbers", key));
  return std::vector<double>(a.data(), a.data() + a.size());
}

/// What the Observation views keep alive.
struct Held {
  std::shared_ptr<harness::Scenario> scenario;
  std::shared_ptr<harness::Session> session;
};

/// Every Session gets its own number; a state names the Session it came from.
long nextSessionId() {
  static long next = 0;
  return ++next;
}

}  // namespace

PySession::PySession(const py::object& scenario, const py::object& controller, bool trace)
    : base_(loadScenario(scenario)), controller_(controller), trace_(trace), id_(nextSessionId()) {
  source_ = controllerSource(controller);
  build(std::nullopt);
}

void PySession::build(std::optional<uint64_t> seed) {
  seed_ = seed;
  auto s = std::make_shared<harness::Scenario>(seed ? seeded(base_, *seed) : base_);
  // The new session is built before the old one goes (a bad scenario leaves the old one usable).
  auto fresh = std::make_shared<harness::Session>(*s, trace_, false, source_);
  session_ = std::move(fresh);
  scenario_ = std::move(s);
  commands_.clear();
  // The Observation views onto this session; its capsule holds the session
  // (and the scenario it refers to) alive while any view is.
  auto* keep = new Held{scenario_, session_};
  const py::capsule owner(keep, [](void* p) { delete static_cast<Held*>(p); });
  obs_ = observationView(session_->observation(), owner);
  stepping_s_ = 0.0;
}

py::object PySession::reset(std::optional<uint64_t> seed) {
  build(seed);
  return obs_;
}

py::object PySession::step(const py::object& tau) {
  const auto t0 = Clock::now();
  if (tau.is_none()) {
    while (session_->step() && !session_->atControlUpdate()) {
    }
  } else {
    const model::Vec5 command = torquesFrom(tau);
    if (!session_->finished()) {
      if (commands_.empty()) commands_.reserve(expectedControlSteps());
      commands_.push_back({session_->engineSteps(), command});
    }
    while (session_->step(&command) && !session_->atControlUpdate()) {
    }
  }
  stepping_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  return obs_;
}

size_t PySession::expectedControlSteps() const {
  const double dt = session_->plant().timestep() * session_->engineStepsPerControl();
  return static_cast<size_t>(std::ceil(scenario_->stop.duration / dt)) + 2;
}

py::dict PySession::result(const std::string& out, bool plots) const {
  if (!session_->finished())
    throw py::value_error(fmt::format("Session.result(): the run is not over (t = {:.4f} s of {} s); step until done",
                                      session_->plant().time(), scenario_->stop.duration));
  harness::RunOptions o;
  o.out_dir = out;
  o.plots = plots;
  o.quiet = true;
  o.render = false;
  const harness::RunResult r = harness::finishRun(*session_, o, stepping_s_);
  static const std::vector<harness::TraceColumn> no_columns;
  static const std::vector<double> no_data;
  const harness::TraceRecorder* t = session_->trace();
  return resultDict(r, t ? t->columns() : no_columns, t ? t->data() : no_data);
}

py::dict PySession::state() const {
  const engine::PlantPhysics p = engine::capturePhysics(session_->plant());
  py::dict d;
  d["t"] = p.time;
  d["qpos"] = arrayOf(p.qpos);
  d["qvel"] = arrayOf(p.qvel);
  d["act"] = arrayOf(p.act);
  d["ctrl"] = arrayOf(p.ctrl);
  d["qacc_warmstart"] = arrayOf(p.qacc_warmstart);
  d["qfrc_applied"] = arrayOf(p.qfrc_applied);
  d["xfrc_applied"] = arrayOf(p.xfrc_applied);
  const controllers::Observation& obs = session_->observation();
  d["stance"] = static_cast<int>(obs.state.stance);
  d["theta"] = py::array_t<double>(5, obs.state.theta.data());
  d["dtheta"] = py::array_t<double>(5, obs.state.dtheta.data());
  d["engine_steps"] = session_->engineSteps();
  d["touchdowns"] = session_->touchdowns();
  d["session"] = id_;
  d["seed"] = seed_ ? py::object(py::int_(*seed_)) : py::object(py::none());
  py::array_t<double> commands({static_cast<py::ssize_t>(commands_.size()), static_cast<py::ssize_t>(6)});
  for (size_t i = 0; i < commands_.size(); ++i) {
    commands.mutable_at(i, 0) = static_cast<double>(commands_[i].first);
    for (int k = 0; k < 5; ++k) commands.mutable_at(i, k + 1) = commands_[i].second(k);
  }
  d["commands"] = commands;
  return d;
}

void PySession::setState(const py::dict& d) {
  for (const char* key : {"session", "engine_steps", "commands", "seed"})
    if (!d.contains(key)) throw py::key_error(fmt::format("Session.set_state: the state has no '{}'", key));
  if (d["session"].cast<long>() != id_)
    throw py::value_error("Session.set_state: the state comes from another Session (use that Session's state())");
  engine::PlantPhysics p;
  p.time = d["t"].cast<double>();
  p.qpos = vectorOf(d, "qpos");
  p.qvel = vectorOf(d, "qvel");
  p.act = vectorOf(d, "act");
  p.ctrl = vectorOf(d, "ctrl");
  p.qacc_warmstart = vectorOf(d, "qacc_warmstart");
  p.qfrc_applied = vectorOf(d, "qfrc_applied");
  p.xfrc_applied = vectorOf(d, "xfrc_applied");
  const long steps = d["engine_steps"].cast<long>();
  const auto commands = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["commands"]);
  if (!commands || (commands.size() > 0 && (commands.ndim() != 2 || commands.shape(1) != 6)))
    throw py::value_error("Session.set_state: 'commands' must be an n x 6 array (engine step, 5 torques)");
  std::vector<std::pair<long, model::Vec5>> history;
  for (py::ssize_t i = 0; commands.size() > 0 && i < commands.shape(0); ++i) {
    model::Vec5 v;
    for (int k = 0; k < 5; ++k) v(k) = commands.at(i, k + 1);
    history.push_back({static_cast<long>(commands.at(i, 0)), v});
  }
  const py::object seed = d["seed"];
  // Replay: a fresh session of the same scenario and seed, stepped to the
  // state's engine step with the same commands, holds the same controller,
  // disturbance and observer state as the session the state came from.
  build(seed.is_none() ? std::nullopt : std::optional<uint64_t>(seed.cast<uint64_t>()));
  const auto t0 = Clock::now();
  size_t next = 0;
  while (session_->engineSteps() < steps && !session_->finished()) {
    if (next < history.size() && history[next].first == session_->engineSteps()) {
      commands_.push_back(history[next]);
      session_->step(&history[next++].second);
    } else {
      session_->step();
    }
  }
  stepping_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  // A state edited by the caller (a perturbed rollout start) overwrites the plant.
  if (!(engine::capturePhysics(session_->plant()) == p)) session_->restorePhysics(p);
}

void bindSession(py::module_& m) {
  py::class_<PySession>(m, "Session")
      .def(py::init<const py::object&, const py::object&, bool>(), py::arg("scenario"),
           py::arg("controller") = py::none(), py::arg("trace") = true)
      .def("reset", &PySession::reset, py::arg("seed") = py::none())
      .def("step", &PySession::step, py::arg("tau") = py::none())
      .def_property_readonly("done", [](const PySession& s) { return s.session().finished(); })
      .def_property_readonly("t", [](const PySession& s) { return s.session().plant().time(); })
      .def_property_readonly("status", [](const PySession& s) { return std::string(harness::toString(s.session().status())); })
      .def_property_readonly("error", [](const PySession& s) { return s.session().error(); })
      .def_property_readonly("touchdowns", [](const PySession& s) { return s.session().touchdowns(); })
      .def_property_readonly("engine_steps", [](const PySession& s) { return s.session().engineSteps(); })
      .def_property_readonly("engine_steps_per_step", [](const PySession& s) { return s.session().engineStepsPerControl(); })
      .def_property_readonly("ankle_actuated", [](const PySession& s) { return s.session().plant().numActuators() == 5; })
      .def_property_readonly("timestep", [](const PySession& s) { return s.session().plant().timestep(); })
      .def_property_readonly("duration", [](const PySession& s) { return s.scenario().stop.duration; })
      .def_property_readonly("max_steps", [](const PySession& s) { return s.scenario().stop.max_steps; })
      .def_property_readonly("name", [](const PySession& s) { return s.scenario().name; })
      .def_property_readonly("controller", [](const PySession& s) { return s.session().controllerName(); })
      .def_property_readonly("observation", &PySession::observation)
      .def("result", &PySession::result, py::arg("out") = "", py::arg("plots") = false)
      .def("state", &PySession::state)
      .def("set_state", &PySession::setState, py::arg("state"));
}

}  // namespace fivelink::python
