#pragma once
/// Time-scale joint trajectories of seed 002 eq. (34): one fifth-order
/// polynomial per absolute link angle, q_d,i(s) = Σ_k a_ik s^k, s ∈ [0, 1]
/// (s = 0 just after an impact, s = 1 at the next impact).
/// Angles are the project's absolute angles (rad, docs/conventions.md
/// "Angles, frames and signs"), chain order
/// 1 stance shank … 5 swing shank. Derivatives are with respect to s.
#include <Eigen/Core>

#include "model/types.h"

namespace fivelink::gait {

using model::Vec5;
/// Coefficients: row i = joint i, column k = power s^k (ascending), rad.
using Coeffs = Eigen::Matrix<double, 5, 6>;

/// q_d(s), q_d'(s), q_d''(s), each 5×1.
struct TrajectoryPoint {
  Vec5 q, dq, ddq;
};

class TimeScaleTrajectory {
 public:
  TimeScaleTrajectory() : a_(Coeffs::Zero()) {}
  explicit TimeScaleTrajectory(const Coeffs& a) : a_(a) {}

  const Coeffs& coeffs() const { return a_; }
  /// Evaluates q_d, q_d', q_d'' at s (any real s; outside [0, 1] the
  /// polynomial is extrapolated). No allocation.
  TrajectoryPoint eval(double s) const;
  Vec5 q(double s) const { return eval(s).q; }
  Vec5 dq(double s) const { return eval(s).dq; }

  /// The quintic through q(0), q(1/2), q(1) with slopes q'(0), q'(1/2), q'(1)
  /// (all 5×1, rad and rad per unit s): the parametrisation used by the
  /// optimiser, which makes the position equality constraints exact.
  static TimeScaleTrajectory fromKnots(const Vec5& q0, const Vec5& qm, const Vec5& q1,
                                       const Vec5& dq0, const Vec5& dqm, const Vec5& dq1);

 private:
  Coeffs a_;
};

}  // namespace fivelink::gait
