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

/// Seed 002 Table 2 (rows s = 1/2 and s = 1, docs/conventions.md "Table 2 rows"), generalised to a
/// step length L: s = 1/2 hip (0, 0.87), heel (0, 0.05); s = 1 hip
/// (0.17·L/0.35, 0.86), heel (L, 0). Torso upright. L in (0, 0.6] m.
struct GaitTargets {
  PostureTarget mid, end;
  static GaitTargets table2(double step_length);
};

/// Absolute angles θ (rad) placing the hip and swing heel at the target.
/// Throws std::invalid_argument when a target is out of the leg's reach.
Vec5 solvePosture(const model::ChainModel& chain, const PostureTarget& target);

}  // namespace fivelink::gait
