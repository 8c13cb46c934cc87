#pragma once
/// The one description of what a run writes: every trace.csv column (from
/// the recorder, controller signals included) and every summary.json key,
/// each with its unit and meaning. `fivelink run` writes it as schema.json
/// beside the outputs; scripts/plots.py selects columns by their quantity.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/output/trace_recorder.h"

namespace fivelink::harness {

struct SummaryKey {
  std::string key;      ///< dotted path; "[]" for array elements ("per_step[].zeta0")
  std::string unit;     ///< "" when dimensionless or not a number
  std::string meaning;
};

/// Every key summary.json can hold: the harness's own, the registered
/// disturbance kinds' ("disturbances[].applied.<leaf>") and observers'
/// ("metrics.<name>..."), so call it after static initialisation. An entry
/// covers the whole subtree below it (e.g. the per-foot {left, right}
/// objects).
const std::vector<SummaryKey>& summaryKeys();

/// The names of the keys the harness itself writes in "metrics" (the first
/// segment of its own "metrics." entries above, the observers' left out),
/// sorted. No observer may take one (observer_registry.h,
/// reserveMetricsNames). Safe to call from a static initialiser.
std::vector<std::string> harnessMetricsNames();

/// {"schema_version": 1, "trace": [...], "summary": [...]}.
nlohmann::json schemaJson(const std::vector<TraceColumn>& trace_columns);

}  // namespace fivelink::harness
