#include "harness/run/run_setup.h"

#include "harness/disturbance/disturbance.h"
#include "harness/run/plant_setup.h"

namespace fivelink::harness {

RunSetup resolveRunSetup(const Scenario& s) {
  model::RobotDescription robot = model::loadRobot(s.plant.robot);
  TerrainPlan terrain = terrainPlan(s.disturbances, s.initial.base_x);
  engine::Plant plant = buildPlant(s, robot, terrain);
  model::FiveLinkModel truth = truthModel(s, robot.params);
  const model::FloatingState start = initialState(s, plant, terrain);
  model::RobotDescription believed =
      s.controller.believed_robot == s.plant.robot ? robot : model::loadRobot(s.controller.believed_robot);
  return RunSetup{.robot = std::move(robot),
                  .believed_robot = std::move(believed),
                  .terrain = std::move(terrain),
                  .truth = std::move(truth),
                  .plant = std::move(plant),
                  .start = start};
}

}  // namespace fivelink::harness
