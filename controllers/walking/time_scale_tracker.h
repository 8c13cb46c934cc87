#pragma once
/// Time-invariant tracker of a time-scale gait, seed 002 eq. (40).
///
/// With e = q_d(s) − θ and ė = q_d'(s)ṡ − θ̇ (rad, rad/s, absolute angles),
/// the closed loop ë = −K_v ė − K_p e (eq. 37) needs
///   τ_gen = D(θ)[q_d''ṡ² + q_d's̈ + K_v ė + K_p e] + C(θ,θ̇)θ̇ + G(θ)    (38)–(39)
/// with B⊥τ_gen = 0 (no ankle actuator, B⊥ = [1 1 1 1 1]). The B⊥ row of
/// (38) fixes s̈, the supplementary input (fifth row of eq. 40):
///   s̈ = −B⊥(D a₀ + Cθ̇ + G) / (B⊥ D q_d'),   a₀ = q_d''ṡ² + K_v ė + K_p e,
/// and the other four rows give the actuator torques u = S⁺τ_gen, where
/// S = model::jointTorqueMap() and S⁺ the left inverse of its columns 1..4.
/// The singularity B⊥Dq_d' = 0 is excluded by the gait's eq. (14) margin.
///
/// s and ṡ are explicit controller state (TimeScaleState), integrated by the
/// caller alongside the plant (ṡ' = s̈) and reset at each impact.
#include "gait/timescale/trajectory.h"
#include "model/five_link_model.h"

namespace fivelink::controllers {

/// Controller state of law (40): the time-scale parameter s (dimensionless)
/// and its rate ṡ (1/s).
struct TimeScaleState {
  double s = 0.0;
  double sdot = 0.0;
};

/// Diagonal PD gains of eq. (37): K_v (1/s), K_p (1/s²). Seed 002 §5 values.
struct TimeScaleGains {
  double kv = 37.5;
  double kp = 350.0;
};

/// q_d(s) past s = 1 (a late touchdown: the ground is lower than planned).
/// Not in the seed, whose gait ends at the impact at s = 1.
enum class PastEnd {
  kQuintic,  ///< the quintic (34) extrapolated: its s⁴, s⁵ terms grow fast
  kQuadratic,  ///< second-order Taylor series at s = 1,
               ///< q_d(1) + q_d'(1)(s − 1) + ½q_d''(1)(s − 1)²: q_d, q_d', q_d''
               ///< stay continuous at s = 1 and nothing grows faster than (s − 1)²
};

struct TimeScaleCommand {
  /// Joint torques (N·m) in model::jointTorqueMap() order: 0 stance ankle
  /// (always 0), 1 stance knee, 2 stance hip, 3 swing hip, 4 swing knee.
  model::Vec5 tau_joint = model::Vec5::Zero();
  double sddot = 0.0;                   ///< s̈ (1/s²), eq. (40) fifth row
  model::Vec5 error = model::Vec5::Zero();  ///< e = q_d(s) − θ (rad)
};

class TimeScaleTracker {
 public:
  /// `believed` is the controller's model (it may differ from the plant).
  /// Throws std::invalid_argument if gains are not positive and finite.
  TimeScaleTracker(const model::FiveLinkModel& believed, const gait::TimeScaleTrajectory& gait,
                   TimeScaleGains gains = {}, PastEnd past_end = PastEnd::kQuintic);

  /// q_d, q_d', q_d'' at s: the gait on [0, 1], beyond 1 per PastEnd.
  gait::TrajectoryPoint desired(double s) const;

  /// Law (40) for the measured pinned-chain state x of the chain rooted at
  /// `stance`, and controller state cs. No allocation.
  TimeScaleCommand step(const model::ChainState& x, model::Leg stance,
                        const TimeScaleState& cs) const;

  /// Controller state just after an impact: s = 0 and ṡ = ζ / (B⊥D(q_d(0))q_d'(0)),
  /// with ζ = B⊥Dθ̇ measured in the post-impact chain `new_stance`.
  TimeScaleState resetAtImpact(const model::ChainState& post, model::Leg new_stance) const;

  /// The state on the gait at cs: θ = q_d(s), θ̇ = q_d'(s)ṡ (zero tracking
  /// error), e.g. the initial state of a run started at s = 0 with ṡ = ṡ0.
  model::ChainState desiredState(const TimeScaleState& cs) const;

  /// Semi-implicit Euler update of (s, ṡ) with s̈ over dt (s), for
  /// fixed-step plants: ṡ += s̈ dt; s += ṡ dt.
  static void advance(TimeScaleState& cs, double sddot, double dt);

  const gait::TimeScaleTrajectory& gait() const { return gait_; }
  const TimeScaleGains& gains() const { return gains_; }
  const model::FiveLinkModel& model() const { return model_; }

 private:
  model::FiveLinkModel model_;
  gait::TimeScaleTrajectory gait_;
  TimeScaleGains gains_;
  PastEnd past_end_;
  Eigen::Matrix<double, 4, 5> s14_pinv_;
};

}  // namespace fivelink::controllers
