#pragma once
/// The walking run's "metrics.convergence" block (the measured return map,
/// gait/return_map_fit.h) and "metrics.audit" block (prediction against
/// engine, harness/metrics/gait_audit.h), as summary.json writes them.
#include <nlohmann/json.hpp>

#include "harness/metrics/gait_audit.h"
#include "harness/metrics/walking_metrics.h"

namespace fivelink::harness {

nlohmann::json convergenceJson(const WalkingResult& walk);
nlohmann::json auditJson(const GaitAudit& audit);

}  // namespace fivelink::harness
