#include "harness/metrics/gait_audit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace fivelink::harness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A quantity's band on the ratio measured / predicted (docs/metrics.md "Audit").
struct RatioBand {
  double lo, hi;
};

/// The measured values over the settled steps: those starting at or after
/// the ζ0 index steps_to_converge (the orbit, not the transient to it), and
/// never the first step; without convergence every step after the first.
struct Measured {
  std::optional<double> step_time, step_length, min_normal_force, max_friction_ratio, peak_torque, swing_clearance;
};

Measured measure(const WalkingResult& w) {
  Measured m;
  const size_t first = std::max<size_t>(1, static_cast<size_t>(w.steps_to_converge.value_or(1)));
  if (w.steps.size() <= first) return m;
  double t = 0.0, len = 0.0, clear = 0.0, fn = kInf, ratio = 0.0, torque = 0.0;
  for (size_t k = first; k < w.steps.size(); ++k) {
    const StepRecord& s = w.steps[k];
    t += s.duration;
    len += s.length;
    clear += s.peak_swing_height;
    fn = std::min(fn, s.min_normal_force);
    ratio = std::max(ratio, s.max_friction_ratio);
    for (double p : s.peak_torque) torque = std::max(torque, p);
  }
  const double n = static_cast<double>(w.steps.size() - first);
  m.step_time = t / n;
  m.step_length = len / n;
  m.swing_clearance = clear / n;
  if (fn < 1e299) m.min_normal_force = fn;  // no single-support sample: not measured
  m.max_friction_ratio = ratio;
  m.peak_torque = torque;
  return m;
}

std::string bandText(const RatioBand& b) {
  if (b.hi == kInf) return fmt::format("ratio >= {}", b.lo);
  if (b.lo == 0.0) return fmt::format("ratio <= {}", b.hi);
  return fmt::format("ratio in [{}, {}]", b.lo, b.hi);
}

AuditRow ratioRow(std::string quantity, std::string unit, std::optional<double> predicted,
                  std::optional<double> measured, RatioBand band) {
  AuditRow r{std::move(quantity), std::move(unit), predicted, measured, std::nullopt, std::nullopt, bandText(band), ""};
  if (!predicted) r.verdict = "no_prediction";
  else if (!measured) r.verdict = "not_measured";
  if (!r.verdict.empty()) return r;
  if (*predicted == 0.0) {
    r.verdict = "no_prediction";  // a ratio to 0 says nothing
    return r;
  }
  r.ratio = *measured / *predicted;
  r.verdict = *r.ratio >= band.lo && *r.ratio <= band.hi ? "ok" : "outside";
  return r;
}

/// The rate: |b_measured − b_predicted| ≤ 0.15 + 2 standard errors of b.
AuditRow rateRow(const WalkingResult& w, std::optional<double> predicted) {
  AuditRow r{"rate", "", predicted, w.convergence.rate, std::nullopt, w.convergence.rate_se,
             "|measured - predicted| <= 0.15 + 2 standard errors", ""};
  if (!predicted) r.verdict = "no_prediction";
  else if (!r.measured) r.verdict = "not_measured";
  if (!r.verdict.empty()) return r;
  if (*predicted != 0.0) r.ratio = *r.measured / *predicted;
  r.verdict = std::abs(*r.measured - *predicted) <= 0.15 + 2.0 * r.measured_se.value_or(0.0) ? "ok" : "outside";
  return r;
}

}  // namespace

std::vector<const AuditRow*> GaitAudit::outside() const {
  std::vector<const AuditRow*> out;
  for (const AuditRow& r : rows)
    if (r.verdict == "outside") out.push_back(&r);
  return out;
}

GaitAudit auditWalk(const WalkingResult& w, const controllers::GaitPrediction* prediction) {
  GaitAudit a;
  const controllers::GaitPrediction none;
  const controllers::GaitPrediction& p = prediction ? *prediction : none;
  a.predicted = prediction != nullptr;
  a.analysis = prediction ? p.analysis : "none: the controller's builder hands no gait prediction";
  a.analysis_failures = p.failures;
  const Measured m = measure(w);
  a.rows.push_back(ratioRow("step_time", "s", p.step_time, m.step_time, {0.9, 1.1}));
  a.rows.push_back(ratioRow("step_length", "m", p.step_length, m.step_length, {0.9, 1.1}));
  a.rows.push_back(ratioRow("zeta0_star", "kg·m²/s", p.zeta0_star, w.convergence.fixed_point, {0.95, 1.05}));
  a.rows.push_back(rateRow(w, p.rate));
  a.rows.push_back(ratioRow("min_normal_force", "N", p.min_normal_force, m.min_normal_force, {0.5, kInf}));
  a.rows.push_back(ratioRow("max_friction_ratio", "", p.max_friction_ratio, m.max_friction_ratio, {0.0, 1.5}));
  a.rows.push_back(ratioRow("peak_torque", "N·m", p.peak_torque, m.peak_torque, {0.0, 2.0}));
  a.rows.push_back(ratioRow("swing_clearance", "m", p.swing_clearance, m.swing_clearance, {0.7, 1.3}));
  return a;
}

std::string auditWarning(const GaitAudit& audit) {
  std::string parts;
  for (const AuditRow* r : audit.outside())
    parts += fmt::format("{}{} {:.4g} vs predicted {:.4g} ({})", parts.empty() ? "" : "; ", r->quantity,
                         *r->measured, *r->predicted, r->band);
  return parts.empty() ? std::string() : "the plant departs from the gait's analysis: " + parts;
}

}  // namespace fivelink::harness
