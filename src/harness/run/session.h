#pragma once
/// One scenario being simulated, split into setup, loop and observers.
///  - Setup (constructor): the plant with the scenario's edits, the truth
///    model, the terrain and the start state resolved once (run_setup.h),
///    the controller built from them, the observers.
///  - Loop (step()): the controller computes torques, the engine steps, and
///    the session publishes typed samples (ControlSample, StepSample,
///    TouchdownEvent: step_observer.h) to its observers. step() allocates
///    nothing: every buffer is reserved in the constructor.
///  - Observers each keep a typed result: contact metrics, tracking and
///    actuation metrics, walking metrics, the stop rules, and the recorders
///    of the trace and the qpos snapshots; the observers of the registry
///    that apply to the run (the DSP force check, a user's own) each give a
///    block of the summary.
/// summary() gathers those results; runner.cc adds the post-run phases
/// (analytic replay, files, plots, renders).
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/evaluation_facts.h"
#include "engine/hunt_crossley_ground.h"
#include "engine/plant.h"
#include "engine/plant_physics.h"
#include "engine/touchdown.h"
#include "harness/config/scenario.h"
#include "harness/core/gait_clock.h"
#include "harness/disturbance/disturbance.h"
#include "harness/metrics/analytic_replay.h"
#include "harness/metrics/contact_metrics.h"
#include "harness/metrics/registered_observers.h"
#include "harness/metrics/stop_rules.h"
#include "harness/metrics/tracking_metrics.h"
#include "harness/metrics/walking_metrics.h"
#include "harness/output/run_summary.h"
#include "harness/output/snapshot_recorder.h"
#include "harness/output/trace_recorder.h"
#include "harness/run/controller_factory.h"
#include "harness/run/run_setup.h"

namespace fivelink::harness {

/// Builds the controller of a session in place of buildController(), from
/// the scenario and the run's start state (RunSetup::start; like every
/// builder it never sees the plant), e.g. a controller written in another language.
/// Empty = buildController().
using ControllerSource = std::function<ControllerBuild(const Scenario&, const model::FloatingState&)>;

/// Thrown by a controller's reset(), compute(), touchdownArmed() or
/// onTouchdown() to end the run with status "error": what() is the one-line
/// error of the summary, `detail` (e.g. a full traceback) goes to error.log.
struct ControllerError : std::runtime_error {
  ControllerError(const std::string& message, std::string detail_text)
      : std::runtime_error(message), detail(std::move(detail_text)) {}
  std::string detail;
};

class Session {
 public:
  /// Builds plant + controller; throws ScenarioError / std::runtime_error on
  /// bad input (MJCF load, bad option).
  Session(const Scenario& scenario, bool record_trace, bool record_snapshots,
          const ControllerSource& controller = {});
  ~Session();

  /// One control step + one engine step. Returns false once the run is over
  /// (duration, step count, fall or divergence).
  /// With `command` (5 joint torques, N·m, in the controller's stance chain,
  /// model::jointTorqueMap order) and at a control update, the controller
  /// still computes (its phase, signals and touchdown arming stay current)
  /// but `command` is the torque held over the control period; between
  /// updates `command` is ignored. The caller checks that it is finite.
  bool step(const model::Vec5* command = nullptr);
  bool finished() const { return finished_; }
  std::string controllerName() const { return controller_->name(); }
  /// How the run stands: kRunning from construction until the run ends, then
  /// kCompleted (stop.duration or stop.max_steps reached), kFell, kDiverged
  /// or kError.
  RunStatus status() const { return status_; }
  /// The divergence or error text ("" while running).
  const std::string& error() const { return error_; }
  /// Engine steps taken since the start.
  long engineSteps() const { return engine_steps_; }
  /// Whether the next step() begins a control period (the controller
  /// computes and a `command` takes effect).
  bool atControlUpdate() const { return engine_steps_ % control_every_ == 0; }
  /// Overwrites the plant's physics (engine/plant_physics.h) and observes
  /// the new state; the controller, disturbances and observers keep their
  /// state. For rollouts from a perturbed state.
  void restorePhysics(const engine::PlantPhysics& physics);
  /// The observers' results so far (complete once finished()).
  RunSummary summary() const;

  const Scenario& scenario() const { return scenario_; }
  const engine::Plant& plant() const { return setup_.plant; }
  const model::FiveLinkModel& truth() const { return setup_.truth; }
  /// The model-side facts the controller's builder handed over for the
  /// evaluation (ControllerBuild::evaluation), e.g. law (40)'s
  /// TimeScaleReplay when it asks for the analytic replay.
  const controllers::EvaluationFacts& evaluationFacts() const { return evaluation_; }
  /// Controller options the builder derived (ControllerBuild::derived_options).
  const std::map<std::string, double>& derivedOptions() const { return derived_options_; }
  int touchdowns() const { return walking_ ? walking_->touchdowns() : 0; }
  /// nullptr unless recording.
  const TraceRecorder* trace() const { return trace_.get(); }
  /// qpos snapshots (time, nq values) for frames and the stick diagram.
  const std::vector<double>& frameSnapshots() const;
  const std::vector<double>& stickSnapshots() const;
  int nq() const { return setup_.plant.nq(); }
  /// What the controller saw at its last update (== the plant's measurement
  /// unless a sensing disturbance acts).
  const controllers::Observation& sensed() const { return sensed_ ? *sensed_ : obs_; }
  /// The true measurement after the last step (the evaluators' view).
  const controllers::Observation& observation() const { return obs_; }
  /// Foot contacts of the last engine step (the forces applied over it).
  const std::array<engine::FootContact, 2>& contacts() const { return contacts_; }
  /// The touchdowns the harness observes itself (pushes after touchdown k).
  const GaitClock& gaitClock() const { return clock_; }
  /// Engine steps per control update (control_rate; 1 without it).
  int engineStepsPerControl() const { return control_every_; }
  /// The ControllerError detail of a run that ended with status "error".
  const std::string& errorDetail() const { return error_detail_; }

 private:
  StepSample sample() const;
  void observe();
  void diverge(RunStatus status, const std::string& message);
  void handleTouchdown();
  void publishStart();
  bool stepUnguarded(const model::Vec5* command);
  void fail(const ControllerError& e);

  const Scenario& scenario_;
  RunSetup setup_;  ///< the plant, truth model, terrain and start state, resolved once
  std::unique_ptr<engine::HuntCrossleyGround> hunt_crossley_;  ///< plant.contact = "hunt_crossley"
  std::unique_ptr<controllers::Controller> controller_;
  controllers::EvaluationFacts evaluation_;
  std::map<std::string, double> derived_options_;
  std::vector<controllers::SignalInfo> signal_info_;
  std::vector<std::string> actuators_;

  // the current measurement (after the last engine step)
  controllers::Observation obs_;
  model::Vec5 tau_ = model::Vec5::Zero();      ///< applied over the step (after the actuation disturbances)
  model::Vec5 command_ = model::Vec5::Zero();  ///< the controller's last torque (held between updates)
  model::Leg command_stance_ = model::Leg::kLeft;  ///< the chain of command_

  // disturbances ([[disturbance]], unknown to the controller)
  std::vector<std::unique_ptr<Disturbance>> disturbances_;
  std::vector<Disturbance*> sensing_, actuation_, forcing_;
  std::unique_ptr<controllers::Observation> sensed_;  ///< the controller's view with sensing disturbances
  GaitClock clock_{model::Leg::kLeft};
  int control_every_ = 1;
  std::vector<double> disturbance_trace_;  ///< their trace values, in column order
  std::vector<size_t> trace_widths_;       ///< trace columns per disturbance
  std::array<engine::FootContact, 2> contacts_{};
  std::array<model::Vec2, 2> foot_W_{};
  double hip_height_ = 0.0;
  std::vector<double> ctrl_, signals_;
  engine::TouchdownDetector touchdown_{20.0, 3};
  long engine_steps_ = 0;
  bool finished_ = false;
  RunStatus status_ = RunStatus::kRunning;
  std::string error_;
  std::string error_detail_;
  double diverged_at_ = -1.0;  ///< s, end time of a diverged run (MuJoCo resets its data)

  // observers, in the order they see each sample
  std::unique_ptr<ContactMetrics> contact_;
  std::unique_ptr<TrackingMetrics> tracking_;
  std::unique_ptr<WalkingMetrics> walking_;
  std::unique_ptr<RegisteredObservers> registered_;  ///< the registry's observers that apply (the force check, ...)
  StopRules stop_;
  std::unique_ptr<TraceRecorder> trace_;
  std::unique_ptr<SnapshotRecorder> snapshots_;
  std::vector<StepObserver*> evaluators_;  ///< see each step before its touchdown is handled
  std::vector<StepObserver*> recorders_;   ///< see each step after it
};

}  // namespace fivelink::harness
