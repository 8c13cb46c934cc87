#pragma once
/// Posture from hip and swing-heel positions (seed 002 §3.2 (ii), Table 2).
/// Positions are in metres relative to the stance foot (x forward, y up).
/// Both knees bend forward (knee ahead of the foot–hip line), the human
/// posture: stance knee flexion θ1 − θ2 > 0 and swing knee flexion θ5 − θ4 > 0.
/// These are the seed's relative knee angles in our absolute angles
/// (the seed's 0 < q2 < π and −π < q4 < 0 with its own sign convention).
#include "model/chain_model.h"

namespace fivelink::gait {

using model::Vec2;
using model::Vec5;

/// One key posture: hip and swing heel (m, stance-foot frame) and the torso
/// absolute angle (rad, 0 = upright).
struct PostureTarget {
  Vec2 hip = Vec2::Zero();
  Vec2 swing_heel = Vec2::Zero();
  double torso = 0.0;
};

/// The postures at s = 1/2 (mid) and s = 1 (end). Their values (seed 002
/// Table 2 by default) come from a posture file (gait/posture_spec.h).
struct GaitTargets {
  PostureTarget mid, end;
};

/// Absolute angles θ (rad) placing the hip and swing heel at the target.
/// Throws std::invalid_argument when a target is out of the leg's reach.
Vec5 solvePosture(const model::ChainModel& chain, const PostureTarget& target);

}  // namespace fivelink::gait
