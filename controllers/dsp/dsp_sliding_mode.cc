#include "controllers/dsp/dsp_sliding_mode.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::controllers {
namespace {

template <int N>
void requireEach(const char* key, const Eigen::Matrix<double, N, 1>& v, double lo, double hi,
                 bool lo_open, bool hi_open) {
  for (int i = 0; i < N; ++i) {
    const double x = v(i);
    const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok) {
      throw std::invalid_argument(fmt::format("dsp_sliding_mode: {}[{}] = {} is outside {}{}, {}{}",
                                              key, i, x, lo_open ? "(" : "[", lo, hi,
                                              hi_open ? ")" : "]"));
    }
  }
}

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

void DspSmcGains::validate() const {
  requireEach<3>("bandwidth (1/s)", bandwidth, 0.0, 1e3, true, false);
  requireEach<5>("eta (N*m)", eta, 0.0, 1e4, false, false);
  requireEach<3>("sigma", sigma, 0.0, 1e4, false, false);
  requireEach<3>("epsilon", epsilon, 0.0, 1e3, true, false);
  requireEach<3>("v", v, 0.0, 1.0, true, true);
  load_sharing.validate();
  if (reaching_free_start && !integral_surface) {
    throw std::invalid_argument(
        "dsp_sliding_mode: reaching_free_start = true requires integral_surface = true");
  }
}

Vec3 DspSmcGains::alpha() const {
  Vec3 a;
  for (int i = 0; i < 3; ++i) a(i) = std::atanh(v(i)) / epsilon(i);  // (21)
  return a;
}

Vec5 equivalentControl(const model::DspTerms& est, const Vec3& dp, const Vec3& u,
                       model::Mat35* C_out, model::Mat53* Cpinv_out) {
  const model::Mat53 Cp = pseudoInverse(est.C);
  if (C_out) *C_out = est.C;
  if (Cpinv_out) *Cpinv_out = Cp;
  return Cp * (u - est.B * dp) + est.H;  // (16)
}

DspSlidingModeController::DspSlidingModeController(const model::DspModel& estimated,
                                                   const DspSmcGains& gains)
    : model_(estimated), gains_(gains) {
  gains_.validate();
  alpha_ = gains_.alpha();
}

std::string DspSlidingModeController::name() const {
  switch (gains_.switching) {
    case DspSwitching::kTanh: return "smc_tanh";
    case DspSwitching::kSgn: return "smc_sgn";
    case DspSwitching::kNone: return "smc_none";
  }
  return "smc";
}

void DspSlidingModeController::reset(const DspMeasurement& m, const DspReferencePoint& r,
                                     DspControllerState& state) const {
  state.integral_e.setZero();
  if (gains_.reaching_free_start) {
    // s(0) = ė + 2Λe + Λ²∫e = 0.
    const Vec3 e = m.p - r.p, de = m.dp - r.dp;
    const Vec3 L = gains_.bandwidth;
    state.integral_e = -(de + 2.0 * L.cwiseProduct(e)).cwiseQuotient(L.cwiseProduct(L));
  }
}

DspControlOutput DspSlidingModeController::compute(const DspMeasurement& m,
                                                   const DspReferencePoint& r, double dt,
                                                   DspControllerState& state) const {
  DspControlOutput out = trackingErrors(m, r);
  const Vec3& L = gains_.bandwidth;
  Vec3 u;
  if (gains_.integral_surface) {
    out.s = out.de + 2.0 * L.cwiseProduct(out.e) + L.cwiseProduct(L).cwiseProduct(state.integral_e);
    u = r.ddp - 2.0 * L.cwiseProduct(out.de) - L.cwiseProduct(L).cwiseProduct(out.e);  // (15)
  } else {
    out.s = out.de + L.cwiseProduct(out.e);
    u = r.ddp - L.cwiseProduct(out.de);
  }
  const model::DspTerms est = model_.terms(m.theta, m.dtheta);
  model::Mat35 C;
  model::Mat53 Cp;
  const Vec5 That = equivalentControl(est, m.dp, u, &C, &Cp);
  // K = abs(Ĉ) η + σ (seed 000 (17)–(19) read as in docs/conventions.md
  // "Sliding-mode law indices": η ∈ R⁵, σ ∈ R³).
  const Vec3 K = C.cwiseAbs() * gains_.eta + gains_.sigma;
  Vec3 w;
  for (int i = 0; i < 3; ++i) {
    double phi = 0.0;
    switch (gains_.switching) {
      case DspSwitching::kTanh: phi = std::tanh(alpha_(i) * out.s(i)); break;  // (18)
      case DspSwitching::kSgn: phi = sgn(out.s(i)); break;                     // (17)
      case DspSwitching::kNone: phi = 0.0; break;
    }
    w(i) = K(i) * phi;
  }
  out.T = shareLoad(model_, est, m.theta, m.dtheta, That - Cp * w, u, gains_.load_sharing);
  finishStep(out, dt, state);
  return out;
}

DspEquivalentController::DspEquivalentController(const model::DspModel& estimated,
                                                 const Vec3& bandwidth,
                                                 const DspLoadSharing& load_sharing)
    : model_(estimated), bandwidth_(bandwidth), load_sharing_(load_sharing) {
  requireEach<3>("bandwidth (1/s)", bandwidth_, 0.0, 1e3, true, false);
  load_sharing_.validate();
}

DspControlOutput DspEquivalentController::compute(const DspMeasurement& m,
                                                  const DspReferencePoint& r, double dt,
                                                  DspControllerState& state) const {
  DspControlOutput out = trackingErrors(m, r);
  const Vec3& L = bandwidth_;
  const Vec3 u = r.ddp - 2.0 * L.cwiseProduct(out.de) - L.cwiseProduct(L).cwiseProduct(out.e);
  const model::DspTerms est = model_.terms(m.theta, m.dtheta);
  out.T = shareLoad(model_, est, m.theta, m.dtheta, equivalentControl(est, m.dp, u), u,
                    load_sharing_);
  finishStep(out, dt, state);  // ∫e kept for diagnostics only
  return out;
}

}  // namespace fivelink::controllers
