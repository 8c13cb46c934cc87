#pragma once
/// What a run is built from, resolved once from the scenario: the robot
/// files, the terrain, the plant's own analytic model, the compiled plant
/// with the scenario's edits and the state the run starts from. The
/// controller factory and the session both take these facts from here, so
/// none of them is computed twice.
#include "engine/plant.h"
#include "harness/config/scenario.h"
#include "harness/core/terrain_plan.h"
#include "model/five_link_model.h"
#include "model/robot_file.h"

namespace fivelink::harness {

struct RunSetup {
  model::RobotDescription robot;           ///< plant.robot
  model::RobotDescription believed_robot;  ///< controller.believed_robot (a copy of `robot` when the same)
  TerrainPlan terrain;                     ///< the terrain disturbances as geometry
  model::FiveLinkModel truth;              ///< what the engine simulates (plant_setup.h truthModel)
  engine::Plant plant;                     ///< compiled, with the [plant] edits and the terrain
  model::FloatingState start;              ///< the [initial] state, base foot on the ground
};

/// Throws ScenarioError or std::runtime_error naming the file and the key.
RunSetup resolveRunSetup(const Scenario& scenario);

}  // namespace fivelink::harness
