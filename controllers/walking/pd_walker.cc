// A joint-space PD walking controller on a committed gait, as one
// self-registering file (docs/extending.md walks through it).
//
// It tracks the gait's reference q_d(s) (seed 002 eq. (34): a quintic in the
// phase s per absolute link angle) with a PD law on the absolute link angles,
// mapped onto the four actuated joints by least squares (the stance ankle is
// left passive):
//   τ_gen   = K_p (q_d(s) − θ) + K_d (q_d'(s) ṡ − θ̇) [+ Ĝ(θ)]
//   τ_joint = pinv(S_int) τ_gen,  τ_ankle = 0
// with S = model::jointTorqueMap() and S_int its four internal-joint columns.
// Ĝ(θ) is the believed model's pinned-chain gravity vector (option
// gravity_compensation, on by default); no other model term is used.
//
// The phase is advanced by a model-free rule:
//   phase = "time" (default): ṡ = the gait's nominal ṡ0 (option sdot
//     overrides it), s = ṡ·(t − t_touchdown);
//   phase = "stance_shank": s = (θ1 − q_d,1(0)) / (q_d,1(1) − q_d,1(0)),
//     ṡ = θ̇1 / (q_d,1(1) − q_d,1(0)): the measured stance-shank angle, which
//     rotates monotonically over the gait's step (on the rigid dehghani
//     plant this rule rocks in place with the default gains: no step).
// Past s = 1 (late touchdown) the reference holds q_d(1). A touchdown is
// accepted once s > arm_s; at a touchdown the legs are relabelled by the
// harness and s restarts from the new stance shank (or from 0 in "time").
#include <algorithm>
#include <stdexcept>

#include <Eigen/QR>
#include <fmt/format.h>

#include "controllers/controller.h"
#include "controllers/controller_registry.h"
#include "controllers/walking/gait_fixed_point.h"
#include "controllers/walking/gait_prediction.h"
#include "controllers/walking/walking_signals.h"
#include "gait/gait_file.h"
#include "gait/gait_start.h"
#include "model/five_link_model.h"

namespace fivelink::controllers {
namespace {

struct PdWalkerOptions {
  double kp = 400.0;  ///< N·m/rad
  double kd = 40.0;   ///< N·m·s/rad
  bool gravity_compensation = true;
  bool time_phase = true;  ///< phase = "time"
  double sdot = 0.0;        ///< 1/s, phase = "time"
  double arm_s = 0.6;
};

class PdWalker final : public Controller {
 public:
  PdWalker(const model::FiveLinkModel& believed, const gait::GaitFile& gait, model::Leg stance0,
           const PdWalkerOptions& o)
      : believed_(believed), traj_(gait.trajectory), o_(o), stance_(stance0) {
    const Eigen::Matrix<double, 5, 4> S_int = model::jointTorqueMap().rightCols<4>();
    internal_pinv_ = S_int.completeOrthogonalDecomposition().pseudoInverse();
    th1_0_ = traj_.eval(0.0).q(0);
    th1_span_ = traj_.eval(1.0).q(0) - th1_0_;
    if (!o_.time_phase && std::abs(th1_span_) < 1e-3)
      throw std::invalid_argument("pd_walk: the gait's stance shank does not rotate (phase = \"stance_shank\")");
  }

  std::string name() const override { return "pd_walk"; }
  model::Leg stance() const override { return stance_; }

  void reset(const Observation& obs) override {
    stance_ = obs.state.stance;
    t_touchdown_ = obs.t;
    updatePhase(obs);
    reference(obs.state);
  }

  void compute(const Observation& obs, double, model::Vec5& tau_joint) override {
    updatePhase(obs);
    const gait::TrajectoryPoint d = reference(obs.state);
    model::Vec5 tau_gen = o_.kp * error_ + o_.kd * (d.dq * sdot_ - obs.state.dtheta);
    if (o_.gravity_compensation) tau_gen += believed_.chain(stance_).gravityVector(obs.state.theta);
    tau_joint(0) = 0.0;
    tau_joint.tail<4>() = internal_pinv_ * tau_gen;
  }

  bool walks() const override { return true; }
  bool touchdownArmed() const override { return s_ > o_.arm_s; }
  void onTouchdown(const Observation& obs) override {
    stance_ = obs.state.stance;
    t_touchdown_ = obs.t;
    updatePhase(obs);
    reference(obs.state);
  }

  std::vector<SignalInfo> signals() const override {
    return phaseTrackingSignals("phase s of the gait's reference q_d(s)");
  }
  void signalValues(double* out) const override {
    out[0] = s_;
    out[1] = sdot_;
    for (int i = 0; i < 5; ++i) out[2 + i] = error_(i);
    for (int i = 0; i < 5; ++i) out[7 + i] = theta_d_(i);
  }

 private:
  void updatePhase(const Observation& obs) {
    if (o_.time_phase) {
      sdot_ = o_.sdot;
      s_ = o_.sdot * (obs.t - t_touchdown_);
    } else {
      s_ = (obs.state.theta(0) - th1_0_) / th1_span_;
      sdot_ = obs.state.dtheta(0) / th1_span_;
    }
  }
  /// q_d(s) with s held in [0, 1]; sets θ_d and e = q_d − θ.
  gait::TrajectoryPoint reference(const model::FloatingState& x) {
    const double s = std::clamp(s_, 0.0, 1.0);
    gait::TrajectoryPoint d = traj_.eval(s);
    if (s != s_) d.dq.setZero();  // the reference holds its end point
    theta_d_ = d.q;
    error_ = theta_d_ - x.theta;
    return d;
  }

  model::FiveLinkModel believed_;
  gait::TimeScaleTrajectory traj_;
  PdWalkerOptions o_;
  model::Leg stance_;
  Eigen::Matrix<double, 4, 5> internal_pinv_;
  double th1_0_ = 0.0, th1_span_ = 1.0;
  double s_ = 0.0, sdot_ = 0.0, t_touchdown_ = 0.0;
  model::Vec5 theta_d_ = model::Vec5::Zero(), error_ = model::Vec5::Zero();
};

std::vector<OptionKey> pdWalkerOptions() {
  const PdWalkerOptions d;
  std::vector<OptionKey> out{
      numberOption("kp", d.kp, 0.0, 1e5, "N·m/rad", "PD stiffness K_p on the absolute link angles", true),
      numberOption("kd", d.kd, 0.0, 1e4, "N·m·s/rad", "PD damping K_d"),
      boolOption("gravity_compensation", d.gravity_compensation,
                 "add the believed model's pinned-chain gravity vector Ĝ(θ)"),
      stringOption("phase", "time", {"time", "stance_shank"},
                   "how s advances: in time at ṡ = sdot from each touchdown, or from the measured stance-shank angle"),
      numberOption("arm_s", d.arm_s, 0.05, 0.95, "(s fraction)", "a touchdown is accepted once s > arm_s"),
  };
  OptionKey sdot = numberOption("sdot", 0.0, 0.0, 100.0, "1/s", "phase = \"time\": the phase rate ṡ", true);
  sdot.fallback = std::monostate{};
  sdot.default_doc = "the gait's sdot0";
  out.push_back(sdot);
  return out;
}

/// The gait's analysis on the plant's model, kept to what a PD tracker
/// inherits from the gait: its geometry (step length, swing clearance), ζ0*
/// and, with the phase advanced in time, the step time 1/ṡ. The orbit's
/// forces, torques and the rate Δζ² are law (40)'s (its time scaling and
/// zero dynamics), which a PD tracker does not keep: left unpredicted.
GaitPrediction pdWalkPrediction(const gait::GaitFile& gait, const BuildInputs& in, const PdWalkerOptions& w) {
  const GaitPrediction full =
      timeScalePrediction(gait::analyzeGait(in.truth, gait.trajectory, {200, gait.mu}, in.initial.stance), gait.mu);
  GaitPrediction p;
  p.analysis = "seed 002 time-scale gait analysis on the plant's model, its geometry only (a PD tracker)";
  p.step_length = full.step_length;
  p.swing_clearance = full.swing_clearance;
  p.zeta0_star = full.zeta0_star;
  if (w.time_phase && w.sdot > 0.0) p.step_time = 1.0 / w.sdot;
  p.failures = full.failures;
  return p;
}

ControllerBuild buildPdWalker(const BuildInputs& in) {
  if (!in.gait_start.gait)
    throw BuildError(fmt::format("{}: controller.type = \"pd_walk\" needs initial.gait (a gait JSON file)",
                                 in.source));
  const Options& o = in.options;
  const gait::GaitFile& gait = *in.gait_start.gait;
  PdWalkerOptions w;
  w.kp = o.number("kp");
  w.kd = o.number("kd");
  w.gravity_compensation = o.boolean("gravity_compensation");
  w.time_phase = o.string("phase") == "time";
  w.sdot = o.given("sdot") ? o.number("sdot") : gait.sdot0;
  w.arm_s = o.number("arm_s");
  ControllerBuild b;
  if (!o.given("sdot")) b.derived_options["sdot"] = w.sdot;
  // Start on the gait: θ = q_d(0), θ̇ = q_d'(0)·k·ṡ0 (k = initial.zeta_scale).
  const model::ChainState x0 = gait::gaitStartState(gait, in.gait_start.zeta_scale);
  startOnOwnState(b, in, x0, "pd_walk", "on its gait at s = 0 (initial.gait)",
                  "initial.zeta_scale scales the start's speed; a disturbance perturbs the walk");
  // The gait's fixed point ζ0* on the true model, for the harness's ζ0 per step.
  if (gait.record.contains("predicted") && gait.record["predicted"].contains("zeta0_star"))
    b.evaluation.add(GaitFixedPoint{gait.record["predicted"]["zeta0_star"].get<double>()});
  b.evaluation.add(pdWalkPrediction(gait, in, w));
  b.controller = std::make_unique<PdWalker>(in.believed, gait, in.initial.stance, w);
  return b;
}

FIVELINK_REGISTER_CONTROLLER("pd_walk",
                             "joint-space PD tracking of a gait's q_d(s), s advanced in time or from the stance shank",
                             pdWalkerOptions(), buildPdWalker);

}  // namespace
}  // namespace fivelink::controllers
