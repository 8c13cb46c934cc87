#pragma once
/// A finished run as the Python module hands it to fivelink.RunResult:
/// {status, summary_json (the summary.json text), trace_columns (list of
/// {name, unit, quantity, meaning}), trace_data (rows x columns float64)}.
#include <pybind11/pybind11.h>

#include <vector>

#include "harness/run/runner.h"
#include "harness/output/trace_recorder.h"

namespace fivelink::python {

namespace py = pybind11;

py::dict resultDict(const harness::RunResult& result, const std::vector<harness::TraceColumn>& columns,
                    const std::vector<double>& data);

}  // namespace fivelink::python
