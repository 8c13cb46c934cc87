#pragma once
/// fivelink._core.score: the robustness card (src/card/card.h) of the
/// scenario's controller or of a Python controller.
#include <pybind11/pybind11.h>

namespace fivelink::python {

void bindCard(pybind11::module_& m);

}  // namespace fivelink::python
