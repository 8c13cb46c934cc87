#pragma once
/// Hybrid invariance of the zero-dynamics manifold by construction
/// (docs/hzd.md "Hybrid invariance"). On y = 0, ẏ = 0 just before impact:
///   q⁻ = H⁻¹ [α_M − h0; θ⁻ − c0],  q̇⁻ = λ(θ⁻) θ̇⁻,  λ⁻ = H⁻¹ [M(α_M − α_{M−1})/(θ⁻ − θ⁺); 1];
/// the impact and relabelling (model/impact.h, seed 002 eqs. 4–6) give
///   q⁺ = E q⁻ + d,  q̇⁺ = E Δ(q⁻) q̇⁻;
/// y⁺ = 0 and s(q⁺) = 0 fix θ⁺ = c0 + c·q⁺ and α_0 = h0 + H0 q⁺, and ẏ⁺ = 0 fixes
///   α_1 = α_0 + (θ⁻ − θ⁺)/M · H0 q̇⁺ / (c·q̇⁺),
/// which does not depend on θ̇⁻ (both sides scale with it). α_2 .. α_M and θ⁻
/// stay free.
#include "gait/hzd/hzd_gait.h"
#include "model/five_link_model.h"

namespace fivelink::gait {

/// The manifold's impact quantities for the gait as it stands.
struct HzdImpact {
  Vec5 q_minus = Vec5::Zero(), dq_minus = Vec5::Zero();  ///< q⁻, λ(θ⁻) (per unit θ̇⁻)
  Vec5 q_plus = Vec5::Zero(), dq_plus = Vec5::Zero();    ///< q⁺, q̇⁺ per unit θ̇⁻ (new chain)
  model::Vec2 impulse = model::Vec2::Zero();             ///< per unit θ̇⁻ (N·s·s/rad)
};

/// Impact of the pre-impact manifold state of `gait` (stance leg `stance`) with θ̇⁻ = 1.
HzdImpact manifoldImpact(const model::FiveLinkModel& model, const HzdGait& gait, model::Leg stance);

/// `gait` with θ⁺, α_0 and α_1 set as above (from θ⁻, α_{M−1}, α_M). θ⁺
/// depends on α_M only, α_1 on θ⁺, so one pass is exact. Throws
/// std::invalid_argument when c·q̇⁺ = 0 (the phase does not advance after impact).
HzdGait closeHybridInvariance(const model::FiveLinkModel& model, const HzdGait& gait, model::Leg stance);

}  // namespace fivelink::gait
