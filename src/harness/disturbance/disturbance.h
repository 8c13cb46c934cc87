#pragma once
/// One [[disturbance]] entry at run time: a class per kind behind this one
/// interface. The session calls each hook at its place in the loop:
///  - set-up: addTerrain() (terrain kinds; plant_setup.h turns the plan into
///    MuJoCo boxes and the ground plane), prepare() (checks against the plant);
///  - each control update: sense() on the observation the controller gets
///    (sensing kinds, in file order), engineStepsPerControl() (control_rate);
///  - each engine step: actuate() on the torque the plant gets (actuation
///    kinds, in file order) and applyForces() before the step (push).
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

class Disturbance {
 public:
  explicit Disturbance(DisturbanceSpec spec) : spec_(std::move(spec)) {}
  virtual ~Disturbance() = default;
  const DisturbanceSpec& spec() const { return spec_; }

  virtual void addTerrain(TerrainPlan& plan) const {}
  /// After the plant is built: checks that need it (throws ScenarioError).
  virtual void prepare(const engine::Plant& plant) {}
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

 private:
  DisturbanceSpec spec_;
};

/// The run-time object of one entry. `truth` is the plant's own model (a
/// delayed state is relabelled with it across touchdowns).
std::unique_ptr<Disturbance> makeDisturbance(const DisturbanceSpec& spec, const model::FiveLinkModel& truth);
std::vector<std::unique_ptr<Disturbance>> makeDisturbances(const std::vector<DisturbanceSpec>& specs,
                                                           const model::FiveLinkModel& truth);

/// The terrain of every terrain entry of `specs`, for a run whose base foot
/// starts at x = `start_x` (initial.base_x): run-in platforms reach back past it.
TerrainPlan terrainPlan(const std::vector<DisturbanceSpec>& specs, double start_x);

// One factory per family (disturbance_<family>.cc).
std::unique_ptr<Disturbance> makePush(const DisturbanceSpec& spec);
std::unique_ptr<Disturbance> makeTerrain(const DisturbanceSpec& spec);
std::unique_ptr<Disturbance> makeSensing(const DisturbanceSpec& spec, const model::FiveLinkModel& truth);
std::unique_ptr<Disturbance> makeActuation(const DisturbanceSpec& spec);

}  // namespace fivelink::harness
