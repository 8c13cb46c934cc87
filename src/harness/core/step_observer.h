#pragma once
/// What Session publishes while it steps, and the interface of the
/// observers that consume it. The data flows one way: the session controls
/// and steps the plant, then hands read-only samples to its observers; each
/// observer accumulates its own typed result. Samples point into the
/// session's buffers and are valid only during the call. Observers must not
/// allocate in onControl/onStep.
#include <array>
#include <span>

#include "controllers/controller.h"
#include "engine/plant.h"
#include "model/types.h"

namespace fivelink::harness {

/// Right after the controller's compute(): what it saw and what it returned.
struct ControlSample {
  double t = 0.0;                          ///< s
  double dt = 0.0;                         ///< control period = engine step, s
  const controllers::Observation* obs = nullptr;
  const model::Vec5* tau = nullptr;        ///< joint torques (chain order of obs->state.stance), N·m
  std::span<const double> signals;         ///< the controller's signals, order of its signals()
};

/// After one engine step: the plant's new state as the harness measures it.
struct StepSample {
  double t = 0.0;                          ///< s
  long engine_step = 0;                    ///< 1 after the first mj_step
  const controllers::Observation* obs = nullptr;  ///< state in the controller's current chain
  const std::array<engine::FootContact, 2>* contacts = nullptr;  ///< per Leg
  const std::array<model::Vec2, 2>* foot_W = nullptr;  ///< foot tips, world (x, z), m, per Leg
  const model::Vec5* tau = nullptr;        ///< the torques applied over this step
  std::span<const double> ctrl;            ///< actuator ctrl values, MJCF actuator order, N·m
  model::Leg stance = model::Leg::kLeft;   ///< the controller's chain base during the step
  bool walking = false;                    ///< the controller walks (touchdowns are detected)
  double hip_height = 0.0;                 ///< hip above the lower foot, m
};

/// A touchdown of the swing foot detected by the harness.
struct TouchdownEvent {
  int index = 0;                           ///< 1 for the first touchdown
  double t = 0.0;                          ///< s
  model::Leg new_stance = model::Leg::kLeft;
  double x_touchdown = 0.0;                ///< world x of the new stance foot, m
  /// State mapped onto the new stance leg (before the controller switches).
  const controllers::Observation* obs_new_stance = nullptr;
  std::span<const double> signals;         ///< the controller's signals just before it switches
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// The initial state, after the controller's reset().
  virtual void onStart(const StepSample& initial) {}
  virtual void onControl(const ControlSample& sample) {}
  virtual void onStep(const StepSample& sample) {}
  virtual void onTouchdown(const TouchdownEvent& event) {}
};

}  // namespace fivelink::harness
