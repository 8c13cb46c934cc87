#pragma once
/// Seed 002 law (40) walking on the engine, through the harness Controller
/// interface: the time-scale tracker (time_scale_tracker.h) plus the hybrid
/// bookkeeping the engine needs.
///  - Touchdown (detected by the harness from MuJoCo contact forces, armed
///    once s > arm_s): legs relabelled, s = 0 and ṡ = ζ / (B⊥D̂(q_d(0))q_d'(0))
///    with ζ the angular momentum about the NEW stance foot including the
///    foot-velocity term (FloatingModel::angularMomentumAbout), which is
///    continuous through the impact (docs/conventions.md, "Touchdown").
///  - Late touchdown (s reaches 1 with no contact, e.g. a down-step): q_d(s)
///    continues past s = 1 until the foot lands or the fall detector stops the
///    run; by default as the quadratic Taylor series of q_d at s = 1
///    (PastEnd::kQuadratic), or as the extrapolated quintic (option
///    late_touchdown = "quintic", whose s⁴, s⁵ terms make ṡ blow up: a fall
///    from a −30 mm step, BADQACC beyond −60 mm). A premature one
///    (up-step) resets at any s > arm_s.
///  - s, ṡ are explicit controller state, advanced with semi-implicit Euler at
///    the engine step.
/// The controller computes torques only. It exposes s, ṡ, the tracking error
/// and q_d(s) as signals; ζ0 per step, convergence and the analytic replay
/// are evaluated by the harness (src/harness/metrics/walking_metrics.h,
/// src/harness/metrics/analytic_replay.h).
#include <vector>

#include "controllers/controller.h"
#include "controllers/walking/time_scale_tracker.h"
#include "gait/gait_file.h"

namespace fivelink::controllers {

struct WalkingOptions {
  TimeScaleGains gains;
  double arm_s = 0.6;         ///< touchdown accepted once s > arm_s, (0, 1)
  double zeta_scale = 1.0;    ///< start with ζ0 = k·ζ0*, i.e. ṡ0 scaled by k
  PastEnd past_end = PastEnd::kQuadratic;  ///< q_d past s = 1 (late touchdown)
};

class WalkingHarnessController final : public Controller {
 public:
  /// `believed`: the controller's model.
  WalkingHarnessController(const model::FiveLinkModel& believed,
                           const gait::GaitFile& gait, model::Leg stance0, const WalkingOptions& options);
  std::string name() const override { return "law40"; }
  model::Leg stance() const override { return stance_; }
  void reset(const Observation& obs) override;
  void compute(const Observation& obs, double dt, model::Vec5& tau_joint) override;
  bool walks() const override { return true; }
  bool touchdownArmed() const override { return cs_.s > options_.arm_s; }
  void onTouchdown(const Observation& obs_new_stance) override;
  /// s, ṡ, e = q_d(s) − θ per link, q_d(s) per link.
  std::vector<SignalInfo> signals() const override;
  void signalValues(double* out) const override;

  /// Initial chain state on the gait: θ = q_d(0), θ̇ = q_d'(0)·k·ṡ0*.
  model::ChainState initialState() const;
  /// Controller state at the start: s = 0, ṡ = k·ṡ0*.
  TimeScaleState initialPhase() const;

 private:
  model::FiveLinkModel believed_;
  gait::GaitFile gait_;
  TimeScaleTracker tracker_;
  WalkingOptions options_;
  model::Leg stance_;
  TimeScaleState cs_;
  TimeScaleCommand last_;
  model::Vec5 last_theta_d_ = model::Vec5::Zero();  ///< q_d(s) of the last step, rad
  /// Trace values q_d(cs_.s) and e = q_d − θ outside compute() (start, relabelling).
  void showReference(const model::Vec5& theta);
  double sdot0_star_ = 0.0;
};

}  // namespace fivelink::controllers
