#pragma once
/// Short vectors of doubles across the Python boundary without allocation:
/// the per-step path of a Python controller (its observation in, its
/// torques and signals out) and of the model functions it calls.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>

#include "model/types.h"

namespace fivelink::python {

namespace py = pybind11;

/// Reads `n` doubles from `src` when it is a float64, 1-D, C-contiguous
/// numpy array of length n, or a list or tuple of n Python floats or ints,
/// with no allocation. False when `src` is anything else (the caller then
/// converts it through numpy, which accepts more and reports what is wrong);
/// no Python error is left set.
inline bool readDoublesFast(PyObject* src, double* out, py::ssize_t n) {
  if (py::array_t<double>::check_(src)) {
    const auto* a = py::detail::array_proxy(src);
    if (!(a->flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) || a->nd != 1 || a->dimensions[0] != n)
      return false;
    std::memcpy(out, a->data, static_cast<size_t>(n) * sizeof(double));
    return true;
  }
  if (!PyList_Check(src) && !PyTuple_Check(src)) return false;
  if (PySequence_Fast_GET_SIZE(src) != n) return false;
  PyObject** items = PySequence_Fast_ITEMS(src);
  for (py::ssize_t i = 0; i < n; ++i) {
    if (PyFloat_Check(items[i])) {
      out[i] = PyFloat_AS_DOUBLE(items[i]);
    } else if (PyLong_Check(items[i])) {
      out[i] = PyLong_AsDouble(items[i]);
      if (out[i] == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        return false;
      }
    } else {
      return false;
    }
  }
  return true;
}

/// A new float64 array of the `n` doubles at `data` (one allocation).
inline py::array_t<double> newArray(const double* data, py::ssize_t n) {
  py::array_t<double> a(n);
  std::memcpy(a.mutable_data(), data, static_cast<size_t>(n) * sizeof(double));
  return a;
}

/// A model function's 5-vector result: a new array when `out` is None, else
/// written into `out` (a writeable float64, 1-D, C-contiguous array of
/// length 5), which is returned. Throws TypeError naming `function` on any
/// other `out`.
inline py::object result5(const model::Vec5& v, const py::object& out, const char* function) {
  if (out.is_none()) return newArray(v.data(), 5);
  PyObject* p = out.ptr();
  const bool ok = py::array_t<double>::check_(p) && py::detail::array_proxy(p)->nd == 1 &&
                  py::detail::array_proxy(p)->dimensions[0] == 5 &&
                  (py::detail::array_proxy(p)->flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) &&
                  (py::detail::array_proxy(p)->flags & py::detail::npy_api::NPY_ARRAY_WRITEABLE_);
  if (!ok)
    throw py::type_error(std::string(function) +
                         ": out must be a writeable, contiguous float64 numpy array of shape (5,), got " +
                         py::repr(out).cast<std::string>());
  std::memcpy(py::detail::array_proxy(p)->data, v.data(), 5 * sizeof(double));
  return out;
}

}  // namespace fivelink::python
