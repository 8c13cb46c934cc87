#include "harness/output/audit_json.h"

namespace fivelink::harness {
namespace {

template <class T>
nlohmann::json valueOrNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

}  // namespace

nlohmann::json convergenceJson(const WalkingResult& w) {
  const gait::ReturnMapFit& f = w.convergence;
  return {{"state", f.state},
          {"band", kConvergenceBand},
          {"first", f.first},
          {"pairs", f.pairs},
          {"fixed_point", valueOrNull(f.fixed_point)},
          {"fixed_point_se", valueOrNull(f.fixed_point_se)},
          {"rate", valueOrNull(f.rate)},
          {"rate_se", valueOrNull(f.rate_se)},
          {"rate_predicted", valueOrNull(w.rate_predicted)},
          {"residual_rms", valueOrNull(f.residual_rms)},
          {"remaining_drift", valueOrNull(f.remaining_drift)},
          {"steps_more", valueOrNull(f.steps_more)},
          {"reason", f.reason.empty() ? nlohmann::json() : nlohmann::json(f.reason)}};
}

nlohmann::json auditJson(const GaitAudit& a) {
  nlohmann::json q = nlohmann::json::object();
  nlohmann::json outside = nlohmann::json::array();
  for (const AuditRow& r : a.rows) {
    q[r.quantity] = {{"unit", r.unit},
                     {"predicted", valueOrNull(r.predicted)},
                     {"measured", valueOrNull(r.measured)},
                     {"ratio", valueOrNull(r.ratio)},
                     {"band", r.band},
                     {"verdict", r.verdict}};
    if (r.measured_se) q[r.quantity]["measured_se"] = *r.measured_se;
    if (r.verdict == "outside") outside.push_back(r.quantity);
  }
  return {{"predicted", a.predicted},
          {"analysis", a.analysis},
          {"analysis_failures", a.analysis_failures},
          {"outside", outside},
          {"quantities", q}};
}

}  // namespace fivelink::harness
