#include "py_controller.h"

#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/run/session.h"
#include "py_doubles.h"

namespace fivelink::python {
namespace {

/// A read-only float64 view of `n` doubles at `data` (shape given), kept
/// alive by `owner`.
py::array viewOf(const double* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                 py::handle owner) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array vecView(const double* data, int n, py::handle owner) {
  return viewOf(data, {n}, {static_cast<py::ssize_t>(sizeof(double))}, owner);
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string stringField(const py::dict& d, const char* key) {
  return d.contains(key) ? py::str(d[key]).cast<std::string>() : std::string();
}

}  // namespace

void bindObservationClass(py::module_& m) {
  // The arrays are instance attributes (set once per view, looked up in the
  // instance dict: the cheapest attribute access Python has, read every
  // control step by a Python controller).
  py::class_<PyObservation>(m, "Observation", py::dynamic_attr(),
                            "What the plant shows a Python controller at one step: t (s), stance (0 left, "
                            "1 right), theta, dtheta (absolute link angles, rad, and rates, rad/s, 5 each), "
                            "p_W_base, v_W_base (base foot position and velocity, m, m/s), p_W_hip, v_W_hip "
                            "(measured hip), foot_force_W (2 x 2: leg, (x, y), N), foot_contact (2, bool). "
                            "Arrays are read-only numpy views onto the harness's buffers.")
      .def_property_readonly("t", &PyObservation::t, "s since the start of the run")
      .def_property_readonly("stance", &PyObservation::stance, "chain-base leg: 0 left, 1 right");
}

model::Leg legFrom(const py::handle& value, const char* what) {
  if (py::isinstance<py::str>(value)) {
    const std::string s = value.cast<std::string>();
    if (s == "left") return model::Leg::kLeft;
    if (s == "right") return model::Leg::kRight;
  } else if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) {
    const long k = py::int_(value.cast<py::object>()).cast<long>();
    if (k == 0) return model::Leg::kLeft;
    if (k == 1) return model::Leg::kRight;
  }
  throw std::invalid_argument(fmt::format("{} must be 0, 1, \"left\" or \"right\" (is {})", what,
                                          py::repr(value).cast<std::string>()));
}

void rethrowAsControllerError(py::error_already_set& e, const char* where) {
  std::string type = "Exception";
  if (e.type()) type = py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string message = oneLine(py::str(e.value()).cast<std::string>());
  std::string detail;
  try {
    const py::object lines =
        py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    detail = py::str("").attr("join")(lines).cast<std::string>();
  } catch (py::error_already_set&) {
    detail = type + ": " + message + "\n";
  }
  detail = fmt::format("Python controller raised in {}:\n{}", where, detail);
  throw harness::ControllerError(message.empty() ? type : type + ": " + message, detail);
}

PyController::PyController(py::object controller) : self_(std::move(controller)) {
  for (const char* required : {"stance", "reset", "compute"})
    if (!py::hasattr(self_, required))
      throw std::invalid_argument(fmt::format("Python controller {} has no {}() method",
                                              py::repr(self_).cast<std::string>(), required));
  compute_ = self_.attr("compute");
  if (py::hasattr(self_, "name")) {
    py::object n = self_.attr("name");
    name_ = py::str(PyCallable_Check(n.ptr()) ? n() : n).cast<std::string>();
  } else {
    name_ = py::str(py::type::handle_of(self_).attr("__name__")).cast<std::string>();
  }
  if (py::hasattr(self_, "walks")) walks_ = self_.attr("walks")().cast<bool>();
  if (py::hasattr(self_, "touchdown_armed")) touchdown_armed_ = self_.attr("touchdown_armed");
  if (py::hasattr(self_, "on_touchdown")) on_touchdown_ = self_.attr("on_touchdown");
  stance_ = legFrom(self_.attr("stance")(), "controller.stance()");
  if (py::hasattr(self_, "signals")) {
    for (const py::handle item : self_.attr("signals")()) {
      const py::dict d = py::reinterpret_borrow<py::object>(item).cast<py::dict>();
      controllers::SignalInfo s;
      s.name = stringField(d, "name");
      if (s.name.empty()) throw std::invalid_argument("Python controller signals(): every signal needs a 'name'");
      s.unit = stringField(d, "unit");
      s.quantity = stringField(d, "quantity");
      s.meaning = stringField(d, "meaning");
      s.index = d.contains("index") ? d["index"].cast<int>() : 0;
      s.foot = stringField(d, "foot");
      s.axis = stringField(d, "axis");
      s.coordinate = stringField(d, "coordinate");
      signal_info_.push_back(std::move(s));
    }
    if (!signal_info_.empty()) {
      if (!py::hasattr(self_, "signal_values"))
        throw std::invalid_argument("Python controller has signals() but no signal_values()");
      signal_values_ = self_.attr("signal_values");
    }
  }
  signal_buffer_.assign(signal_info_.size(), 0.0);
}

PyController::~PyController() {
  py::gil_scoped_acquire gil;
  obs_object_ = py::object();
  compute_ = touchdown_armed_ = on_touchdown_ = signal_values_ = py::object();
  self_ = py::object();
}

py::object observationView(const controllers::Observation& obs, py::handle owner) {
  py::object holder = py::cast(PyObservation{});
  PyObservation& v = holder.cast<PyObservation&>();
  v.obs = &obs;
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  v.theta = vecView(obs.state.theta.data(), 5, owner);
  v.dtheta = vecView(obs.state.dtheta.data(), 5, owner);
  v.p_W_base = vecView(obs.state.p_W_base.data(), 2, owner);
  v.v_W_base = vecView(obs.state.v_W_base.data(), 2, owner);
  v.p_W_hip = vecView(obs.p_W_hip.data(), 2, owner);
  v.v_W_hip = vecView(obs.v_W_hip.data(), 2, owner);
  const auto row = reinterpret_cast<const char*>(obs.foot_force_W[1].data()) -
                   reinterpret_cast<const char*>(obs.foot_force_W[0].data());
  v.foot_force_W = viewOf(obs.foot_force_W[0].data(), {2, 2}, {row, d}, owner);
  static_assert(sizeof(bool) == 1);
  v.foot_contact = py::array(py::dtype("bool"), {2}, {static_cast<py::ssize_t>(sizeof(bool))},
                             obs.foot_contact.data(), owner);
  py::detail::array_proxy(v.foot_contact.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  v.owner = py::reinterpret_borrow<py::object>(owner);
  for (const auto& [name, array] : {std::pair<const char*, py::array*>{"theta", &v.theta}, {"dtheta", &v.dtheta},
                                    {"p_W_base", &v.p_W_base}, {"v_W_base", &v.v_W_base}, {"p_W_hip", &v.p_W_hip},
                                    {"v_W_hip", &v.v_W_hip}, {"foot_force_W", &v.foot_force_W},
                                    {"foot_contact", &v.foot_contact}})
    holder.attr(name) = *array;
  return holder;
}

py::object& PyController::view(const controllers::Observation& obs) {
  if (viewed_ == &obs) return obs_object_;
  // The arrays point into `obs`; their base is a capsule that frees nothing
  // (the session owns the buffers).
  const py::capsule owner(static_cast<const void*>(&obs), [](void*) {});
  obs_object_ = observationView(obs, owner);
  viewed_ = &obs;
  return obs_object_;
}

void PyController::readStance() { stance_ = legFrom(self_.attr("stance")(), "controller.stance()"); }

void PyController::readSignals() {
  if (signal_info_.empty()) return;
  const py::object values = signal_values_();
  if (readDoublesFast(values.ptr(), signal_buffer_.data(), static_cast<py::ssize_t>(signal_buffer_.size()))) return;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a || a.size() != static_cast<py::ssize_t>(signal_buffer_.size()))
    throw harness::ControllerError(
        fmt::format("ValueError: signal_values() must return {} numbers (one per signals() entry)",
                    signal_buffer_.size()),
        "");
  std::memcpy(signal_buffer_.data(), a.data(), signal_buffer_.size() * sizeof(double));
}

void PyController::reset(const controllers::Observation& obs) {
  try {
    self_.attr("reset")(view(obs));
    readStance();
    readSignals();
  } catch (py::error_already_set& e) {
    rethrowAsControllerError(e, "reset()");
  } catch (const std::invalid_argument& e) {
    throw harness::ControllerError(std::string("ValueError: ") + e.what(), e.what());
  }
}

namespace {

constexpr const char* kExpectedTorques =
    "expected 5 finite joint torques in N m (a 1-D sequence: stance ankle, stance knee, stance hip, "
    "swing hip, swing knee)";

std::string shortRepr(const py::handle& v) {
  std::string r = oneLine(py::repr(v).cast<std::string>());
  if (r.size() > 80) r = r.substr(0, 77) + "...";
  return r;
}

}  // namespace

void PyController::badTorques(const char* type, const std::string& what) const {
  throw harness::ControllerError(
      fmt::format("{}: controller '{}': compute() returned {}, {}", type, name_, what, kExpectedTorques), "");
}

void PyController::compute(const controllers::Observation& obs, double dt, model::Vec5& tau_joint) {
  try {
    PyObject* args[] = {view(obs).ptr(), dtObject(dt)};
    const py::object out = py::reinterpret_steal<py::object>(PyObject_Vectorcall(compute_.ptr(), args, 2, nullptr));
    if (!out) throw py::error_already_set();
    // A float64 array or a list or tuple of 5 floats is read in place; the
    // rest goes through numpy, which also says what is wrong.
    if (!readDoublesFast(out.ptr(), tau_joint.data(), 5)) {
      if (out.is_none()) badTorques("TypeError", "None");
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out);
      if (!a) {
        PyErr_Clear();
        badTorques("TypeError", fmt::format("a {} ({})",
                                                 py::str(py::type::handle_of(out).attr("__name__")).cast<std::string>(),
                                                 shortRepr(out)));
      }
      if (a.ndim() != 1) {
        std::string shape = "(";
        for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
        shape += a.ndim() == 1 ? ",)" : ")";
        badTorques("ValueError", fmt::format("an array of shape {} ({})", shape, shortRepr(out)));
      }
      if (a.size() != 5)
        badTorques("ValueError", fmt::format("{} values ({})", a.size(), shortRepr(out)));
      std::memcpy(tau_joint.data(), a.data(), 5 * sizeof(double));
    }
    if (!tau_joint.allFinite()) badTorques("ValueError", fmt::format("a non-finite torque ({})", shortRepr(out)));
    readSignals();
  } catch (py::error_already_set& e) {
    rethrowAsControllerError(e, fmt::format("compute() at t = {:.4f} s", obs.t).c_str());
  }
}

PyObject* PyController::dtObject(double dt) {
  if (!dt_object_ || dt_value_ != dt) {
    dt_object_ = py::float_(dt);
    dt_value_ = dt;
  }
  return dt_object_.ptr();
}

bool PyController::touchdownArmed() const {
  if (!touchdown_armed_) return walks_;
  try {
    return touchdown_armed_().cast<bool>();
  } catch (py::error_already_set& e) {
    rethrowAsControllerError(e, "touchdown_armed()");
  } catch (const py::cast_error& e) {
    throw harness::ControllerError(std::string("TypeError: touchdown_armed() must return a bool: ") + e.what(), "");
  }
}

void PyController::onTouchdown(const controllers::Observation& obs) {
  try {
    if (on_touchdown_) on_touchdown_(view(obs));
    readStance();
    readSignals();
  } catch (py::error_already_set& e) {
    rethrowAsControllerError(e, "on_touchdown()");
  } catch (const std::invalid_argument& e) {
    throw harness::ControllerError(std::string("ValueError: ") + e.what(), e.what());
  }
}

void PyController::signalValues(double* out) const {
  for (size_t i = 0; i < signal_buffer_.size(); ++i) out[i] = signal_buffer_[i];
}

}  // namespace fivelink::python
