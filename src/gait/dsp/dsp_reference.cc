#include "gait/dsp/dsp_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

namespace fivelink::gait {
namespace {

void requireRange(const char* key, double v, double lo, double hi) {
  if (!std::isfinite(v) || !(v > lo) || !(v <= hi)) {
    throw std::invalid_argument(
        fmt::format("dsp_reference: {} = {} is outside ({}, {}]", key, v, lo, hi));
  }
}

// Quintic smoothstep e(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on t ∈ [0, T], 1 after.
void smoothstep(double t, double T, double& e, double& de, double& dde) {
  if (t >= T) { e = 1.0; de = 0.0; dde = 0.0; return; }
  if (t <= 0.0) { e = 0.0; de = 0.0; dde = 0.0; return; }
  const double s = t / T;
  e = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  de = 30.0 * s * s * (1.0 - s) * (1.0 - s) / T;
  dde = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (T * T);
}

}  // namespace

Quintic::Quintic(double T, double x0, double v0, double a0, double x1, double v1, double a1) {
  requireRange("quintic duration (s)", T, 0.0, 1e3);
  c_[0] = x0;
  c_[1] = v0;
  c_[2] = 0.5 * a0;
  // Remaining coefficients from x(T), ẋ(T), ẍ(T).
  Eigen::Matrix3d A;
  A << std::pow(T, 3), std::pow(T, 4), std::pow(T, 5),
       3 * T * T, 4 * std::pow(T, 3), 5 * std::pow(T, 4),
       6 * T, 12 * T * T, 20 * std::pow(T, 3);
  const Eigen::Vector3d b(x1 - (c_[0] + c_[1] * T + c_[2] * T * T), v1 - (c_[1] + 2 * c_[2] * T),
                          a1 - 2 * c_[2]);
  const Eigen::Vector3d c = A.partialPivLu().solve(b);
  c_[3] = c(0);
  c_[4] = c(1);
  c_[5] = c(2);
}

void Quintic::eval(double t, double& x, double& v, double& a) const {
  x = c_[0] + t * (c_[1] + t * (c_[2] + t * (c_[3] + t * (c_[4] + t * c_[5]))));
  v = c_[1] + t * (2 * c_[2] + t * (3 * c_[3] + t * (4 * c_[4] + t * 5 * c_[5])));
  a = 2 * c_[2] + t * (6 * c_[3] + t * (12 * c_[4] + t * 20 * c_[5]));
}

DspStepReference::DspStepReference(const DspStepParams& prm) : params_(prm) {
  requireRange("step (m)", prm.step, 0.1, 1.2);
  requireRange("duration (s)", prm.duration, 0.0, 2.0);
  for (int k = 0; k < 3; ++k) {
    q_[k] = Quintic(prm.duration, prm.p0(k), prm.dp0(k), prm.ddp0(k), prm.p1(k), prm.dp1(k),
                    prm.ddp1(k));
  }
}

DspReferencePoint DspStepReference::at(double t) const {
  DspReferencePoint r;
  for (int k = 0; k < 3; ++k) q_[k].eval(t, r.p(k), r.dp(k), r.ddp(k));
  return r;
}

DspRegulationReference::DspRegulationReference(const DspRegulationParams& prm) : params_(prm) {
  requireRange("step (m)", prm.step, 0.1, 1.2);
  requireRange("duration (s)", prm.duration, 0.0, 60.0);
  requireRange("ramp (s)", prm.ramp, 0.0, prm.duration);
  requireRange("shift_period (s)", prm.shift_period, 0.0, 1e3);
  requireRange("height_period (s)", prm.height_period, 0.0, 1e3);
  requireRange("trunk_period (s)", prm.trunk_period, 0.0, 1e3);
}

DspReferencePoint DspRegulationReference::at(double t) const {
  const auto& P = params_;
  const double wx = 2 * M_PI / P.shift_period, wy = 2 * M_PI / P.height_period,
               wt = 2 * M_PI / P.trunk_period;
  const double sx = std::sin(wx * t), cx = std::cos(wx * t);
  const double sy = std::sin(wy * t), sth = std::sin(wt * t);
  // g, ġ, g̈ (sin² ω t = (1 − cos 2ωt)/2).
  const double c2 = std::cos(2 * wx * t), s2 = std::sin(2 * wx * t);
  const Vec3 g(P.shift_amplitude * sx, -P.dip * 0.5 * (1 - c2) + P.height_amplitude * sy,
               P.trunk_amplitude * sth);
  const Vec3 dg(P.shift_amplitude * wx * cx,
                -P.dip * wx * s2 + P.height_amplitude * wy * std::cos(wy * t),
                P.trunk_amplitude * wt * std::cos(wt * t));
  const Vec3 ddg(-P.shift_amplitude * wx * wx * sx,
                 -P.dip * 2 * wx * wx * c2 - P.height_amplitude * wy * wy * sy,
                 -P.trunk_amplitude * wt * wt * sth);
  double e, de, dde;
  smoothstep(t, P.ramp, e, de, dde);
  DspReferencePoint r;
  r.p = P.centre + e * g;
  r.dp = de * g + e * dg;
  r.ddp = dde * g + 2 * de * dg + e * ddg;
  return r;
}

std::unique_ptr<DspReference> makeDspReference(const std::string& name) {
  if (name == "step") return std::make_unique<DspStepReference>();
  if (name == "regulation") return std::make_unique<DspRegulationReference>();
  throw std::invalid_argument(fmt::format(
      "dsp_reference: unknown reference '{}' (allowed: step, regulation)", name));
}

DspReachReport checkReach(const DspReference& ref, const model::DspModel& model, double dt) {
  requireRange("reach sampling dt (s)", dt, 0.0, ref.duration());
  DspReachReport rep;
  rep.min_margin = 1e9;
  const int n = static_cast<int>(std::ceil(ref.duration() / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, ref.duration());
    const Vec3 p = ref.at(t).p;
    const model::Vec2 d = model.hipToFootDistances(model::Vec2(p(0), p(1)));
    rep.max_lead_distance = std::max(rep.max_lead_distance, d(0));
    rep.max_rear_distance = std::max(rep.max_rear_distance, d(1));
    rep.min_margin = std::min({rep.min_margin, model.leadLegLength() - d(0),
                               model.rearLegLength() - d(1)});
  }
  return rep;
}

}  // namespace fivelink::gait
