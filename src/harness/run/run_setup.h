#pragma once
/// What a run is built from, resolved once from the scenario: the robot
/// files, the terrain, the plant's own analytic model, the compiled plant
/// with the scenario's edits and the state the run starts from. The
/// controller factory and the session both take these facts from here, so
/// none of them is computed twice; nothing else in a run computes them.
#include <memory>
#include <string>
#include <vector>

#include "engine/plant.h"
#include "harness/config/scenario.h"
#include "harness/core/terrain_plan.h"
#include "model/five_link_model.h"
#include "model/robot_file.h"

namespace fivelink::harness {

struct RunSetup {
  std::shared_ptr<const model::RobotDescription> robot;           ///< plant.robot
  std::shared_ptr<const model::RobotDescription> believed_robot;  ///< controller.believed_robot
  TerrainPlan terrain;                     ///< the terrain entries as geometry
  model::FiveLinkModel truth;              ///< what the engine simulates (plant_setup.h truthModel)
  engine::Plant plant;                     ///< compiled once, with the [plant] edits and the terrain
  model::FloatingState start;              ///< the [initial] state, base foot on the ground
  /// With a user MJCF: where it differs from plant.robot (plant_setup.h plantModelDifferences).
  std::vector<std::string> model_differences;
};

/// Throws ScenarioError or std::runtime_error naming the file and the key.
/// The robot files the parse read (Scenario's ReadRobot) are not read again.
RunSetup resolveRunSetup(const Scenario& scenario);

}  // namespace fivelink::harness
