#pragma once
/// fivelink._core.Session (py_session.cc): a harness::Session owned and
/// stepped from Python, one control period per step().
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "harness/config/scenario.h"
#include "harness/run/session.h"

namespace fivelink::python {

namespace py = pybind11;

class PySession {
 public:
  /// `scenario`: a path or a dict (py_scenario.h); `controller`: None (the
  /// scenario's own) or a Python controller; `trace`: record the trace.
  PySession(const py::object& scenario, const py::object& controller, bool trace);

  /// A fresh run of the scenario (seed: the seeded disturbances' seeds, see
  /// seeded() in py_session.cc; None: the scenario's own). Returns the
  /// observation.
  py::object reset(std::optional<uint64_t> seed);
  /// One control period (engine_steps_per_step engine steps) with the
  /// scenario's controller, or with `tau` (5 joint torques, N m) held over
  /// it. Returns the observation (the same object, updated in place).
  py::object step(const py::object& tau);
  /// The finished run as a result dict (py_result.h); with `out`, the run's
  /// files are written there as `fivelink run` writes them.
  py::dict result(const std::string& out, bool plots) const;
  /// The plant's physics plus what restores the rest (engine step count,
  /// commands given, seed, session id).
  py::dict state() const;
  /// Restores a state() of this Session: replays the run to its engine step
  /// (same commands), then, if the caller edited the plant values,
  /// overwrites the plant with them.
  void setState(const py::dict& state);

  const harness::Session& session() const { return *session_; }
  const harness::Scenario& scenario() const { return *scenario_; }
  py::object observation() const { return obs_; }

 private:
  void build(std::optional<uint64_t> seed);
  size_t expectedControlSteps() const;

  harness::Scenario base_;  ///< as loaded; reset(seed) derives scenario_ from it
  py::object controller_;
  harness::ControllerSource source_;
  bool trace_ = true;
  long id_ = 0;
  std::optional<uint64_t> seed_;
  std::shared_ptr<harness::Scenario> scenario_;
  std::shared_ptr<harness::Session> session_;
  py::object obs_;  ///< fivelink.Observation viewing session_->observation()
  /// step(tau) commands: (engine step at which it took effect, torques).
  std::vector<std::pair<long, model::Vec5>> commands_;
  double stepping_s_ = 0.0;  ///< wall time inside step(), s
};

void bindSession(py::module_& m);

}  // namespace fivelink::python
