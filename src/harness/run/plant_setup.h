#pragma once
/// The plant a scenario describes: the MJCF with the scenario's edits, which
/// the controller does not know about (link scaling, contact softness,
/// friction, the terrain), and the state the run starts from. Each takes
/// the facts a run resolves once (run_setup.h: the robot file read, the
/// terrain plan); resolveRunSetup() is the one caller in a run.
#include <memory>
#include <string>
#include <vector>

#include "engine/plant.h"
#include "harness/config/scenario.h"
#include "harness/core/terrain_plan.h"
#include "model/five_link_model.h"
#include "model/robot_file.h"

namespace fivelink::harness {

/// plant.mjcf, or the MJCF generated from plant.robot, compiled (once per
/// process per text) with a box for every terrain box, before any [plant]
/// edit. Throws ScenarioError or std::runtime_error naming the file and the key.
/// A generated plant's compiled model is kept per process per robot
/// description object (`robot`, from model::loadRobotShared).
engine::Plant loadPlant(const Scenario& scenario, const std::shared_ptr<const model::RobotDescription>& robot,
                        const TerrainPlan& terrain);
/// The [plant] edits on a loaded plant: timestep, link scaling, contact
/// softness, friction, the terrain's boxes and ground plane.
void editPlant(engine::Plant& plant, const Scenario& scenario, const TerrainPlan& terrain);

/// Height of the ground under the base foot at the start: 0, or the terrain
/// there (e.g. the platform of a down-step the robot starts on).
double startGroundHeight(const Scenario& scenario, const TerrainPlan& terrain);

/// With a user MJCF: where the MJCF as written (`unedited`, loadPlant())
/// differs from plant.robot, "link quantity: robot -> mjcf".
std::vector<std::string> plantModelDifferences(const Scenario& s, const model::RobotDescription& robot,
                                               const engine::Plant& unedited);

/// The plant's own analytic model: plant.robot with plant.scale applied (with
/// a user MJCF: the inertial data and lengths of the MJCF as written,
/// `unedited`, engine/mjcf_robot_check.h) (what the engine simulates, not
/// what the controller believes).
model::FiveLinkModel truthModel(const Scenario& scenario, const model::PhysicalParams& robot,
                                const engine::Plant& unedited);

/// The [initial] state, with the base foot on the ground. On Hunt-Crossley
/// ground the stance foot starts at its static penetration under the full
/// weight shared by its contact spheres, (m g / (N k_v))^(1/n) (seed 002
/// eq. (41) at rest): an elastic contact would otherwise bounce at t = 0.
model::FloatingState initialState(const Scenario& scenario, const engine::Plant& plant, const TerrainPlan& terrain);

}  // namespace fivelink::harness
