#pragma once
/// The one serializer of run results: summary.json and the metric cells of a
/// sweep's results.csv come from here. Every key it writes is described,
/// with its unit, in output_schema.cc (a test checks both agree).
#include <nlohmann/json.hpp>

#include "harness/output/run_summary.h"

namespace fivelink::harness {

/// The "metrics" object: every observer's result.
nlohmann::json metricsJson(const RunSummary& run);
/// The whole summary.json object: status, times, "metrics", and for walking
/// runs the ζ0 keys again at the top level.
nlohmann::json summaryJson(const RunSummary& run);

}  // namespace fivelink::harness
