#pragma once
/// One [[disturbance]] entry at run time: a class per kind behind this one
/// interface, registered with its kind's keys from its own file
/// (disturbance_registry.h). A kind's class overrides the hooks it uses;
/// the registration finds which (hooks()), and the session calls each entry
/// that uses a hook at its place in the loop, in file order:
///  - set-up: addTerrain() (terrain_plan.h; plant_setup.h turns the plan into
///    MuJoCo boxes and the ground plane), prepare() (checks against the plant);
///  - each control update: sense() on the observation the controller gets,
///    engineStepsPerControl() (a slower controller);
///  - each engine step: actuate() on the torque the plant gets and
///    applyForces() before the step.
/// None of it is visible to the controller. The loop hooks allocate nothing.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "engine/plant.h"
#include "harness/config/disturbance_spec.h"
#include "harness/core/gait_clock.h"
#include "harness/core/terrain_plan.h"
#include "harness/core/trace_column.h"
#include "model/five_link_model.h"

namespace fivelink::harness {

/// The loop hooks a class overrides (makeDisturbanceOf in disturbance_registry.h).
struct DisturbanceHooks {
  bool sense = false;    ///< sense()
  bool actuate = false;  ///< actuate()
  bool forces = false;   ///< applyForces()
};

class Disturbance {
 public:
  explicit Disturbance(DisturbanceSpec spec) : spec_(std::move(spec)) {}
  virtual ~Disturbance() = default;
  const DisturbanceSpec& spec() const { return spec_; }

  /// The ground the entry adds (from its spec alone: it is asked before the plant exists).
  virtual void addTerrain(TerrainPlan& plan) const {}
  /// After the plant is built: checks that need it (throws ScenarioError).
  /// `truth` is the plant's own model and outlives the run.
  virtual void prepare(const engine::Plant& plant, const model::FiveLinkModel& truth) {}
  /// Engine steps per control update (control_rate); 1 = every step.
  virtual int engineStepsPerControl() const { return 1; }
  /// The measurement the controller gets, once per control update.
  virtual void sense(controllers::Observation& obs) {}
  /// The joint torques (chain order of `stance`) over the next engine step of dt s.
  virtual void actuate(model::Vec5& tau, model::Leg stance, double dt) {}
  /// Before each engine step starting at time t (s).
  virtual void applyForces(engine::Plant& plant, const GaitClock& clock, double t, double dt) {}
  /// Extra trace.csv columns and their values at a row.
  virtual std::vector<TraceColumn> traceColumns() const { return {}; }
  virtual void traceValues(double* out) const {}
  virtual DisturbanceRecord record() const;

  const DisturbanceHooks& hooks() const { return hooks_; }
  void setHooks(const DisturbanceHooks& hooks) { hooks_ = hooks; }

 private:
  DisturbanceSpec spec_;
  DisturbanceHooks hooks_;
};

/// The run-time object of one entry, from its kind's registered factory.
/// Throws ScenarioError for a kind that is not registered.
std::unique_ptr<Disturbance> makeDisturbance(const DisturbanceSpec& spec);
std::vector<std::unique_ptr<Disturbance>> makeDisturbances(const std::vector<DisturbanceSpec>& specs);

/// The terrain of every entry of `specs` that adds any, for a run whose base
/// foot starts at x = `start_x` (initial.base_x): run-in platforms reach back past it.
TerrainPlan terrainPlan(const std::vector<DisturbanceSpec>& specs, double start_x);

}  // namespace fivelink::harness
