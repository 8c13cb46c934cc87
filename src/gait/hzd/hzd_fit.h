#pragma once
/// An HZD gait through the same motion as a time-scale gait (seed 002 eq. 34):
/// the start of the HZD design (docs/hzd.md "Design").
/// With the given coordinates, θ⁻ = c0 + c·q_d(1) and α_M = h0 + H0 q_d(1) (the
/// same pre-impact posture, hence the same step length), α_{M−1} from the
/// slope dy/dθ of the time-scale gait at s = 1, θ⁺, α_0, α_1 by hybrid
/// invariance (gait/hzd/hzd_invariance.h), and α_2 .. α_{M−2} by least squares on
/// y(q_d(s_k)) at 201 samples of s. Deterministic.
#include "gait/hzd/hzd_gait.h"
#include "gait/timescale/trajectory.h"
#include "model/five_link_model.h"

namespace fivelink::gait {

/// Throws std::invalid_argument when the phase is not strictly monotone along
/// the time-scale gait or the degree is outside [4, 20].
HzdGait fitHzdToTimeScale(const model::FiveLinkModel& model, const TimeScaleTrajectory& traj, model::Leg stance,
                          int degree, const HzdCoordinates& coords = jointAngleCoordinates());

}  // namespace fivelink::gait
