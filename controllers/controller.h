#pragma once
/// The one interface through which the harness drives any controller.
///
/// A controller sees only analytic-model types: the harness maps MuJoCo's
/// state into an Observation (absolute angles, base = the controller's chain
/// base foot) and applies the returned joint torques. Controllers never see
/// engine data. Internal state (s, ṡ, ∫e) lives in explicit structs inside the
/// implementations and is reset through reset()/onTouchdown().
#include <array>
#include <string>
#include <vector>

#include "model/types.h"

namespace fivelink::controllers {

/// What the plant shows the controller at one control step.
struct Observation {
  double t = 0.0;                  ///< s since the start of the run
  model::FloatingState state;      ///< base = foot of state.stance (== controller stance())
  std::array<model::Vec2, 2> foot_force_W{model::Vec2::Zero(), model::Vec2::Zero()};  ///< N, per Leg
  std::array<bool, 2> foot_contact{false, false};                                    ///< per Leg
  /// Hip position/velocity measured directly (world, m, m/s): a position
  /// sensor that does not depend on the controller's belief of link lengths.
  model::Vec2 p_W_hip = model::Vec2::Zero(), v_W_hip = model::Vec2::Zero();
};

/// One exposed value. `quantity` says what it is, so that evaluators and
/// plots select it by meaning, never by a name prefix:
///   tracking_error (index = link 1..5 for joint space, or coordinate),
///   reference_angle (index), phase, phase_rate, sliding_surface (index),
///   predicted_ground_force (foot = "lead" | "rear", axis = "x" | "z").
struct SignalInfo {
  std::string name;      ///< trace.csv column
  std::string unit;      ///< SI unit ("rad", "m", "N", "1/s", "" for none)
  std::string quantity;  ///< see above
  std::string meaning;   ///< one line for schema.json
  int index = 0;         ///< 1-based index where it applies, else 0
  std::string foot, axis, coordinate;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  /// Leg whose foot is the chain base; the harness maps the state with it.
  virtual model::Leg stance() const = 0;
  /// Called once before the first compute().
  virtual void reset(const Observation& obs) = 0;
  /// One control step of length dt (s). Writes the joint torques in the order
  /// of model::jointTorqueMap() for stance(): (stance ankle, stance knee,
  /// stance hip, swing hip, swing knee), N·m. Must not allocate.
  virtual void compute(const Observation& obs, double dt, model::Vec5& tau_joint) = 0;

  /// Walking controllers return true: the harness then detects touchdowns of
  /// the swing foot and calls onTouchdown() with the state mapped onto the
  /// new stance leg (the old swing leg); the controller switches stance().
  virtual bool walks() const { return false; }
  /// Whether the harness may detect a touchdown now (e.g. after mid-swing).
  virtual bool touchdownArmed() const { return false; }
  virtual void onTouchdown(const Observation& obs_new_stance) {}

  /// Values the controller exposes at each step (its internal state, its
  /// reference or its model's predictions), described once after
  /// construction. The harness records them in trace.csv and schema.json and
  /// evaluates them (tracking-error statistics, the DSP force check); the
  /// controller itself computes torques only.
  virtual std::vector<SignalInfo> signals() const { return {}; }
  /// Current values, in the order of signals(). Must not allocate.
  virtual void signalValues(double* out) const {}
};

}  // namespace fivelink::controllers
