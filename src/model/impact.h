#pragma once
/// Rigid, plastic, instantaneous impact of the swing foot (seed 002 §2.2,
/// hypotheses H1–H3) and leg relabelling (eqs. 4–6).
///
/// Impact: solve the KKT system on the floating model
///   M(q)(q̇⁺ − q̇⁻) = J_sᵀ Λ,   J_s q̇⁺ = 0
/// where J_s is the swing-foot Jacobian (2×7) and Λ the impulse (N·s). The
/// old stance foot leaves the ground without impulse (H3).
/// Relabel: the old swing leg becomes the chain base,
///   θ⁺ = E θ⁻ + d,  E = antidiag(1), d = (−π, −π, 0, π, π),  θ̇⁺ = E θ̇⁻,
/// and the base foot moves to the old swing foot.
#include "model/floating_model.h"
#include "model/five_link_model.h"

namespace fivelink::model {

struct ImpactResult {
  FloatingState post;      ///< relabelled post-impact state, new base foot at rest
  Vec2 impulse = Vec2::Zero();  ///< Λ on the new stance foot, world frame, N·s
};

/// Relabel the legs only (no velocity jump). relabel(relabel(s)) == s.
FloatingState relabel(const FloatingState& s, const FiveLinkModel& model);

/// Plastic impact at the swing foot followed by relabelling. The pre-impact
/// state uses chain model.chain(s.stance); the result uses the other chain.
ImpactResult rigidImpact(const FloatingState& pre, const FiveLinkModel& model);

/// The 5×5 relabelling permutation E and offset d (seed 002 eq. 6).
Mat5 relabelMatrix();
Vec5 relabelOffset();

}  // namespace fivelink::model
