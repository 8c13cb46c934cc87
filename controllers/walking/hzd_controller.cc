// HZD walking (Westervelt, Grizzle and Koditschek 2003) as one self-registering
// controller type, `controller.type = "hzd"` (docs/hzd.md "The controller").
//
// The law is controllers/walking/hzd_output_law.h: input-output linearisation of the
// gait's outputs y = h0 + H0 q − h_d(s(q)) on the believed model,
//   u = (L_gL_f h)⁻¹ (v − L_f²h),  v = −K_P y/ε² − K_D ẏ/ε,
// optionally clipped to the robot's torque limit. The phase θ(q) = c0 + c·q
// is measured, so the law has no internal state.
// Touchdown as for law (40): the harness detects the swing foot's touchdown
// from the contact forces once s(q) > arm_s, relabels the legs and calls
// onTouchdown(), which switches the stance chain; nothing else is reset.
// A late touchdown (s past 1) runs on with h_d extrapolated beyond s = 1.
// The run starts on the manifold at θ⁺ with σ = k·σ⁺* (k = initial.zeta_scale).
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "controllers/controller.h"
#include "controllers/controller_registry.h"
#include "controllers/walking/gait_fixed_point.h"
#include "controllers/walking/gait_prediction.h"
#include "controllers/walking/hzd_output_law.h"
#include "controllers/walking/walking_signals.h"
#include "gait/gait_robot.h"
#include "gait/hzd/hzd_gait_file.h"
#include "gait/hzd/hzd_zero_dynamics.h"
#include "model/robot_file.h"

namespace fivelink::controllers {
namespace {

struct HzdOptions {
  HzdGains gains;
  double arm_s = 0.6;
};

class HzdController final : public Controller {
 public:
  HzdController(const model::FiveLinkModel& believed, const gait::HzdGait& gait, model::Leg stance0,
                const HzdOptions& o, double torque_limit)
      : law_(believed, gait, o.gains, torque_limit), o_(o), stance_(stance0) {}

  std::string name() const override { return "hzd"; }
  model::Leg stance() const override { return stance_; }
  void reset(const Observation& obs) override {
    stance_ = obs.state.stance;
    show(obs.state.theta, obs.state.dtheta);
  }
  void compute(const Observation& obs, double, model::Vec5& tau_joint) override {
    last_ = law_.step({obs.state.theta, obs.state.dtheta}, stance_);
    tau_joint = last_.tau_joint;
    show(obs.state.theta, obs.state.dtheta);
  }
  bool walks() const override { return true; }
  bool touchdownArmed() const override { return s_ > o_.arm_s; }
  void onTouchdown(const Observation& obs) override {
    stance_ = obs.state.stance;
    show(obs.state.theta, obs.state.dtheta);
  }
  /// s, ṡ, e = q(θ) − θ per link (q(θ) the manifold's configuration at the
  /// measured phase: e = 0 ⇔ y = 0), q(θ) per link.
  std::vector<SignalInfo> signals() const override {
    return phaseTrackingSignals("HZD phase s = (theta(q) - theta+)/(theta- - theta+)");
  }
  void signalValues(double* out) const override {
    out[0] = s_;
    out[1] = sdot_;
    for (int i = 0; i < 5; ++i) out[2 + i] = ref_(i) - theta_(i);
    for (int i = 0; i < 5; ++i) out[7 + i] = ref_(i);
  }

 private:
  void show(const model::Vec5& theta, const model::Vec5& dtheta) {
    const gait::HzdGait& g = law_.gait();
    const double phase = g.phase(theta);
    s_ = g.phaseOf(phase);
    sdot_ = g.c().dot(dtheta) / g.thetaSpan();
    theta_ = theta;
    ref_ = g.manifold(phase).q;
  }

  HzdOutputLaw law_;
  HzdOptions o_;
  model::Leg stance_;
  HzdCommand last_;
  double s_ = 0.0, sdot_ = 0.0;
  model::Vec5 theta_ = model::Vec5::Zero(), ref_ = model::Vec5::Zero();
};

std::vector<OptionKey> hzdOptions() {
  const HzdOptions o;
  return {
      stringOption("gait", "", {}, "the HZD gait file (method = \"hzd\"), relative to the scenario's folder or the data root"),
      numberOption("kp", o.gains.kp, 0.0, 1e3, "(1)", "K_P of v = -K_P y/eps^2 - K_D ydot/eps", true),
      numberOption("kd", o.gains.kd, 0.0, 1e3, "(1)", "K_D of v = -K_P y/eps^2 - K_D ydot/eps", true),
      numberOption("epsilon", o.gains.epsilon, 0.0, 1.0, "s", "eps: output poles at -1/eps for K_P = 1, K_D = 2",
                   true),
      boolOption("saturate", false, "clip each joint torque to the robot file's actuators.torque_limit"),
      numberOption("arm_s", o.arm_s, 0.05, 0.95, "(s fraction)", "a touchdown is accepted once s(q) > arm_s"),
  };
}

/// The gait path by the rule of scenario files: the scenario's folder, then the data root.
std::string findGait(const std::string& written, const std::string& scenario) {
  namespace fs = std::filesystem;
  const fs::path p(written);
  if (p.is_absolute()) return p.string();
  const fs::path beside = fs::path(scenario).parent_path() / p;
  if (fs::is_regular_file(beside)) return fs::absolute(beside).lexically_normal().string();
  return common::dataPath(p).string();
}

ControllerBuild buildHzd(const BuildInputs& in) {
  const Options& o = in.options;
  if (o.string("gait").empty())
    throw BuildError(fmt::format("{}: controller.type = \"hzd\" needs controller.options.gait (an HZD gait file)",
                                 in.source));
  const std::string path = findGait(o.string("gait"), in.source);
  gait::HzdGaitFile file;
  try {
    file = gait::loadHzdGaitFile(path);
  } catch (const std::exception& e) {
    throw BuildError(fmt::format("{}: {}", o.where("gait"), e.what()));
  }
  // The gait runs on the robot it was designed for (the plant's robot file, by hash).
  const model::RobotDescription robot = model::loadRobot(in.robot);
  const std::string mismatch = gait::robotMismatch(gait::robotShell(file), path, robot);
  if (!mismatch.empty()) throw BuildError(fmt::format("{}: {}", o.where("gait"), mismatch));
  HzdOptions h;
  h.gains.kp = o.number("kp");
  h.gains.kd = o.number("kd");
  h.gains.epsilon = o.number("epsilon");
  h.arm_s = o.number("arm_s");
  const double limit = o.boolean("saturate") ? robot.torque_limit : std::numeric_limits<double>::infinity();
  // The start and the prediction: the restricted map on the TRUE model.
  const gait::HzdAnalysis a = gait::analyzeHzdGait(in.truth, file.gait, in.initial.stance, {200, file.mu});
  if (!a.exists)
    throw BuildError(fmt::format("{}: the gait has no periodic orbit on the plant's model (zeta2-* = {})",
                                 o.where("gait"), a.zeta2_minus_star));
  const double sigma0 = in.gait_start.zeta_scale * a.sigma_plus_star;
  const gait::TrajectoryPoint p = file.gait.manifold(file.gait.thetaPlus());
  const double inertia = (in.truth.chain(in.initial.stance).massMatrix(p.q) * p.dq).sum();
  ControllerBuild b;
  // Starting on the gait's manifold is the design (the law keeps y = 0 from
  // there): a given initial.theta/initial.dtheta is refused, not ignored.
  startOnOwnState(b, in, {p.q, p.dq * (sigma0 / inertia)}, "hzd",
                  "on its gait's zero-dynamics manifold at theta+ with sigma = initial.zeta_scale * sigma+*",
                  "initial.zeta_scale scales the start's speed; a disturbance perturbs the walk");
  b.evaluation.add(GaitFixedPoint{a.sigma_plus_star});
  b.evaluation.add(hzdPrediction(a, file.mu));
  b.controller = std::make_unique<HzdController>(in.believed, file.gait, in.initial.stance, h, limit);
  return b;
}

FIVELINK_REGISTER_CONTROLLER("hzd",
                             "hybrid zero dynamics: input-output linearisation of Bezier virtual constraints, walking",
                             hzdOptions(), buildHzd);

}  // namespace
}  // namespace fivelink::controllers
