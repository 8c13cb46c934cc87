#pragma once
/// Optional null-space torque distribution for the DSP controllers (NOT in
/// seed 000; the seed's Ĉ⁻ distribution leaves the constraint force λ to
/// chance, see docs/conventions.md "Sliding-mode law indices" and
/// docs/results/muwu2004.md).
///
/// With N = I − Ĉ⁻Ĉ (5×5, Ĉ N = 0), T' = T + N z leaves p̈ of (13) unchanged
/// and moves λ of (12b):  λ̂(T') = λ̂(T) + A z,  A = −S_c2⁻¹ S_b2 N (2×5).
/// z = A⁺ (λ_d − λ̂(T)) (minimum norm) puts the predicted rear-foot force at
///   λ_d = β F̂_tot,  F̂_tot = m̂ (Ĵ_G θ̈ + J̇_G θ̇) + m̂ g ŷ  (total ground force)
///   β = clamp(x̂_G / L, β_min, 1 − β_min)  (static share of the rear foot)
/// so both feet push along F_tot (equal friction ratio |F_x|/F_y, the least
/// possible needed μ) and statically the leading ankle carries no moment.
/// θ̈ is the one the commanded p̈ implies on the estimated model (9).
///
/// Variant zero_lead_ankle: use the two null-space directions instead for
///   (S⁻¹T')_0 = 0            (no leading-ankle torque: CoP under the ankle)
///   λ̂ × F̂_tot = 0            (λ̂ parallel to F̂_tot: equal friction ratios)
/// which also fixes the split between the feet (the moment balance).
#include "controllers/dsp/dsp_controller.h"

namespace fivelink::controllers {

struct DspLoadSharing {
  bool enabled = false;
  double min_share = 0.1;  ///< β_min, [0, 0.5)
  bool zero_lead_ankle = false;
  void validate() const;
};

/// The redistributed T'; `lambda_d_out` (optional) receives λ_d (N, world).
/// `terms` = est.terms(theta, dtheta) at the measured state.
Vec5 shareLoad(const model::DspModel& est, const model::DspTerms& terms, const Vec5& theta,
               const Vec5& dtheta, const Vec5& T, const Vec3& ddp_commanded,
               const DspLoadSharing& opts, model::Vec2* lambda_d_out = nullptr);

}  // namespace fivelink::controllers
