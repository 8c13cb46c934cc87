#pragma once
/// Prediction against engine: each quantity the gait's analysis predicts
/// (controllers/walking/gait_prediction.h) beside its value measured on the plant in
/// a walking run, their ratio and a verdict against the quantity's band
/// (docs/metrics.md "Audit" says why each band is what it is). Measured over
/// the settled steps, from the ζ0 index steps_to_converge on (the orbit, not
/// the transient to it) and never the first step (it leaves the start,
/// which initial.zeta_scale may set off the orbit).
#include <optional>
#include <string>
#include <vector>

#include "controllers/walking/gait_prediction.h"
#include "harness/metrics/walking_metrics.h"

namespace fivelink::harness {

/// One quantity of the audit. verdict: "ok" (inside the band), "outside",
/// "no_prediction" (the analysis does not predict it for this controller),
/// "not_measured" (the run has no such measurement, e.g. too few steps).
struct AuditRow {
  std::string quantity, unit;
  std::optional<double> predicted, measured, ratio;  ///< ratio = measured / predicted
  std::optional<double> measured_se;                 ///< the rate's standard error
  std::string band;     ///< the band as text, e.g. "ratio in [0.9, 1.1]"
  std::string verdict;
};

struct GaitAudit {
  bool predicted = false;  ///< the controller's builder handed a GaitPrediction
  std::string analysis;    ///< which analysis, or why there is none
  std::vector<AuditRow> rows;
  std::vector<std::string> analysis_failures;  ///< the analysis's failed conditions
  /// The rows outside their band.
  std::vector<const AuditRow*> outside() const;
};

/// The audit of a walking run. `prediction` null: every row "no_prediction".
GaitAudit auditWalk(const WalkingResult& walk, const controllers::GaitPrediction* prediction);

/// One line naming every quantity outside its band, with measured,
/// predicted and band; empty when none is.
std::string auditWarning(const GaitAudit& audit);

}  // namespace fivelink::harness
