#pragma once
/// The boundary postures of a seed 002 gait design (§3.2 (ii)): the hip and
/// swing-heel positions and torso angle at s = 1/2 and s = 1, the step
/// length, and the bounds within which `--free-postures` lets the optimiser
/// move them. Read from a TOML table (models/gaits/table2_postures.toml holds
/// Table 2; a robot file can embed the same table):
///
///   step_length = 0.35                              # m, (0, 0.6]
///   [mid]  hip = [x, y]  swing_heel = [x, y]  torso = θ   # s = 1/2
///   [end]  hip = [x, y]  torso = θ                          # s = 1, heel at (L, 0)
///   [free.mid] hip_x, hip_y, swing_heel_x, swing_heel_y, torso = [lo, hi]
///   [free.end] hip_x, hip_y, torso = [lo, hi]
///
/// Metres from the stance foot (x forward, y up), torso absolute (rad, 0 =
/// upright). Every key is required, unknown keys are errors, and every
/// fixed value must lie inside its bounds.
#include <array>
#include <string>

#include <Eigen/Dense>

#include "config/toml_reader.h"
#include "gait/inverse_kinematics.h"

namespace fivelink::gait {

/// The eight posture coordinates the optimiser may free, in this order.
enum class PostureCoord {
  kMidHipX, kMidHipY, kMidHeelX, kMidHeelY, kMidTorso, kEndHipX, kEndHipY, kEndTorso
};
inline constexpr int kPostureCoords = 8;

struct PostureSpec {
  struct Bound {
    double lo = 0.0, hi = 0.0;
  };
  double step_length = 0.0;  ///< m; 0 = not loaded
  GaitTargets targets;       ///< end.swing_heel = (step_length, 0)
  std::array<Bound, kPostureCoords> bounds{};  ///< [lo, hi] per PostureCoord
  std::string source;        ///< file (or file:table) it was read from

  bool loaded() const { return step_length > 0.0; }
  /// The same postures for step length L: the end hip x and its bounds scale
  /// by L / step_length, the end heel moves to (L, 0). L in (0, 0.6] m.
  PostureSpec atStep(double L) const;
  /// The coordinates of `targets` (PostureCoord order).
  Eigen::Matrix<double, kPostureCoords, 1> coords() const;
  /// Targets with the given coordinates (the end heel at (step_length, 0)).
  GaitTargets targetsAt(const Eigen::Matrix<double, kPostureCoords, 1>& p) const;
  /// Throws std::invalid_argument naming the bound when a corner of a free
  /// box is out of the leg's reach for `chain` (so the IK never fails
  /// inside the bounds).
  void checkReach(const model::ChainModel& chain) const;
};

/// Dotted key of a coordinate's bound, e.g. "free.end.hip_x".
const char* postureBoundKey(PostureCoord c);

/// Parses a posture table. Throws std::invalid_argument
/// "SOURCE:LINE: key 'end.hip' ..." naming the key and the allowed range.
PostureSpec parsePostureSpec(const config::Table& table, const std::string& source);
/// Reads a posture file (TOML). Throws std::invalid_argument on a missing
/// file, a syntax error or a bad key.
PostureSpec loadPostureSpec(const std::string& path);

}  // namespace fivelink::gait
