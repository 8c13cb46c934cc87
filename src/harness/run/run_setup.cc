#include "harness/run/run_setup.h"

#include "harness/disturbance/disturbance.h"
#include "harness/run/plant_setup.h"

namespace fivelink::harness {
namespace {

/// The robot file `key` names: as the parse read it, else read now.
std::shared_ptr<const model::RobotDescription> robotFile(const ReadRobot& read, const std::string& key) {
  return read.of(key) ? read.file : model::loadRobotShared(key);
}

}  // namespace

RunSetup resolveRunSetup(const Scenario& s) {
  std::shared_ptr<const model::RobotDescription> robot = robotFile(s.plant.robot_read, s.plant.robot);
  std::shared_ptr<const model::RobotDescription> believed =
      s.controller.believed_robot == s.plant.robot ? robot
                                                   : robotFile(s.controller.believed_robot_read,
                                                               s.controller.believed_robot);
  TerrainPlan terrain = terrainPlan(s.disturbances, s.initial.base_x);
  engine::Plant plant = loadPlant(s, robot, terrain);
  model::FiveLinkModel truth = truthModel(s, robot->params, plant);
  std::vector<std::string> differences = plantModelDifferences(s, *robot, plant);
  editPlant(plant, s, terrain);
  const model::FloatingState start = initialState(s, plant, terrain);
  return RunSetup{.robot = std::move(robot),
                  .believed_robot = std::move(believed),
                  .terrain = std::move(terrain),
                  .truth = std::move(truth),
                  .plant = std::move(plant),
                  .start = start,
                  .model_differences = std::move(differences)};
}

}  // namespace fivelink::harness
