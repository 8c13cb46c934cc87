#pragma once
/// The plant a scenario describes: the MJCF with the scenario's edits, which
/// the controller does not know about (link scaling, contact softness,
/// friction, the stair), and the state the run starts from.
///
/// A run resolves these once (run_setup.h); the one-argument forms resolve
/// the robot file and the terrain themselves, for a single use.
#include "engine/plant.h"
#include "harness/config/scenario.h"
#include "harness/core/terrain_plan.h"
#include "model/five_link_model.h"
#include "model/robot_file.h"

namespace fivelink::harness {

/// Loads plant.mjcf and applies the [plant] edits. Throws ScenarioError or
/// std::runtime_error naming the file and the key.
engine::Plant buildPlant(const Scenario& scenario);
/// The same from plant.robot already read and the scenario's terrain plan.
engine::Plant buildPlant(const Scenario& scenario, const model::RobotDescription& robot, const TerrainPlan& terrain);

/// Height of the ground under the base foot at the start: 0, or the platform
/// of a down-step (plant.step.height < 0) that the robot starts on.
double startGroundHeight(const Scenario& scenario);
double startGroundHeight(const Scenario& scenario, const TerrainPlan& terrain);

/// With a user MJCF: where it differs from plant.robot, "link quantity: robot -> mjcf".
std::vector<std::string> plantModelDifferences(const Scenario& s);

/// The plant's own analytic model: plant.robot with plant.scale applied (with
/// a user MJCF: the MJCF's inertial data and lengths, engine/mjcf_robot_check.h)
/// (what the engine simulates, not what the controller believes).
model::FiveLinkModel truthModel(const Scenario& scenario);
/// The same from plant.robot's parameters already read.
model::FiveLinkModel truthModel(const Scenario& scenario, const model::PhysicalParams& robot);

/// The [initial] state, with the base foot on the ground. On Hunt-Crossley
/// ground the stance foot starts at its static penetration under the full
/// weight shared by its contact spheres, (m g / (N k_v))^(1/n) (seed 002
/// eq. (41) at rest): an elastic contact would otherwise bounce at t = 0.
model::FloatingState initialState(const Scenario& scenario, const engine::Plant& plant);
model::FloatingState initialState(const Scenario& scenario, const engine::Plant& plant, const TerrainPlan& terrain);

}  // namespace fivelink::harness
