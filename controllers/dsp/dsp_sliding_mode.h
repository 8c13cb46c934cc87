#pragma once
/// Sliding-mode DSP controller of seed 000 eqs. (14)–(18), (21), with the
/// reading of indices and signs of docs/conventions.md "Sliding-mode law
/// indices", and its equivalent control alone (16), the computed-torque
/// baseline in p.
///
///   e = p − p_d,  s = ė + 2Λe + Λ² ∫e           (14)  (integral surface)
///                 s = ė + Λe                      (variant without ∫e)
///   u = p̈_d − K_d ė − K_p e, K_d = 2Λ, K_p = Λ²   (15)  (ṡ = p̈ − u)
///                 u = p̈_d − Λ ė                  (variant without ∫e)
///   T̂ = Ĉ⁻ u − Ĉ⁻ B̂ ṗ + Ĥ                         (16)
///   T = T̂ − Ĉ⁻ (K ∘ φ(s)),  K = abs(Ĉ) η + σ ∈ R³  (17)/(18)
///   φ(s)_i = tanh(α_i s_i), α_i = atanh(v_i)/ε_i   (18), (21)
///   φ(s)_i = sgn(s_i)                               (17), chattering variant
/// Units: Λ 1/s; η ∈ R⁵ model-error bound per component of T (generalised
/// force on θ1..θ5, N·m, NOT joint order); σ ∈ R³ margin
/// (m/s², m/s², rad/s²); ε ∈ R³ boundary-layer width of s (m/s, m/s, rad/s);
/// v ∈ (0, 1)³ the ratio of (20).
/// Ĉ, B̂, Ĥ are evaluated on the estimated model at the measured θ, θ̇; e and
/// B̂ṗ use the measured p, ṗ.
#include "controllers/dsp/dsp_controller.h"
#include "controllers/dsp/dsp_load_sharing.h"

namespace fivelink::controllers {

enum class DspSwitching { kTanh, kSgn, kNone };

struct DspSmcGains {
  Vec3 bandwidth{30.0, 30.0, 30.0};      ///< Λ diagonal, 1/s, (0, 1e3]
  Vec5 eta{20.0, 20.0, 20.0, 10.0, 10.0};  ///< η, N·m, [0, 1e4]
  Vec3 sigma{0.5, 0.5, 0.5};            ///< σ, [0, 1e4]
  Vec3 epsilon{0.05, 0.05, 0.1};        ///< ε, (0, 1e3]
  Vec3 v{0.9, 0.9, 0.9};                ///< (20) ratio, (0, 1)
  DspSwitching switching = DspSwitching::kTanh;
  bool integral_surface = true;
  /// reset() sets ∫e so that s(0) = 0 (no reaching phase); needs the integral surface.
  bool reaching_free_start = false;
  /// Optional null-space load sharing (not in the seed; dsp_load_sharing.h).
  DspLoadSharing load_sharing;
  /// Throws std::invalid_argument naming the gain and its allowed range.
  void validate() const;
  /// α of (21), 1/(m/s) or 1/(rad/s).
  Vec3 alpha() const;
};

class DspSlidingModeController final : public DspController {
 public:
  /// `estimated` is copied. Throws on invalid gains.
  DspSlidingModeController(const model::DspModel& estimated, const DspSmcGains& gains);
  std::string name() const override;
  void reset(const DspMeasurement& m, const DspReferencePoint& r,
             DspControllerState& state) const override;
  DspControlOutput compute(const DspMeasurement& m, const DspReferencePoint& r, double dt,
                           DspControllerState& state) const override;
  const DspSmcGains& gains() const { return gains_; }

 private:
  model::DspModel model_;
  DspSmcGains gains_;
  Vec3 alpha_;
};

/// Equivalent control alone, eq. (16) with u of (15) (no integral term, no
/// switching): the computed-torque baseline in p.
class DspEquivalentController final : public DspController {
 public:
  /// bandwidth Λ (1/s, (0, 1e3]): K_d = 2Λ, K_p = Λ².
  DspEquivalentController(const model::DspModel& estimated, const Vec3& bandwidth,
                          const DspLoadSharing& load_sharing = {});
  std::string name() const override { return "equivalent"; }
  DspControlOutput compute(const DspMeasurement& m, const DspReferencePoint& r, double dt,
                           DspControllerState& state) const override;

 private:
  model::DspModel model_;
  Vec3 bandwidth_;
  DspLoadSharing load_sharing_;
};

/// T̂ of eq. (16) for a commanded p̈ = u: Ĉ⁻ (u − B̂ ṗ) + Ĥ, terms at the
/// measured state, ṗ measured. Also returns Ĉ (for K of (17)).
Vec5 equivalentControl(const model::DspTerms& est, const Vec3& dp_measured, const Vec3& u,
                       model::Mat35* C_out = nullptr, model::Mat53* Cpinv_out = nullptr);

}  // namespace fivelink::controllers
