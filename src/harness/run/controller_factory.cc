#include "harness/run/controller_factory.h"

#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "common/file_text_cache.h"
#include "gait/gait_file.h"
#include "gait/gait_robot.h"
#include "harness/run/plant_setup.h"
#include "model/five_link_model.h"
#include "model/robot_file.h"

namespace fivelink::harness {

namespace {

/// The gait file of `path`, read and validated once per process per file
/// text (a sweep's runs share one): the JSON parse is most of a walking run's
/// setup otherwise. An edited file is read again.
std::shared_ptr<const gait::GaitFile> cachedGaitFile(const std::string& path) {
  static auto* cache = new common::FileTextCache<std::shared_ptr<const gait::GaitFile>>();  // lives until exit
  return cache->get(path, [](const std::string& p) {
    return std::make_shared<const gait::GaitFile>(gait::loadGaitFile(p));  // throws on a bad file
  });
}

/// A gait runs only on the robot it was designed for: the controller's
/// believed robot file must have the gait's robot hash (gait/gait_robot.h).
void checkGaitRobot(const Scenario& s, const gait::GaitFile& gait, const model::RobotDescription& believed) {
  std::string mismatch;
  try {
    mismatch = gait::robotMismatch(gait, s.initial.gait, believed);
  } catch (const std::invalid_argument& e) {  // an older gait naming no robot under models/robots/
    throw ScenarioError(fmt::format("{}: key 'initial.gait': {}", s.source, e.what()));
  }
  if (mismatch.empty()) return;
  const std::string designed_file =
      gait.robot.file.empty() ? gait.robot.name : std::filesystem::absolute(gait.robot.file).string();
  throw ScenarioError(fmt::format(
      "{}: key 'initial.gait': {}; design a gait for the believed robot (fivelink gait optimize --robot FILE), "
      "or, to run this gait on another plant on purpose (a model-mismatch experiment), set "
      "controller.believed_robot = \"{}\" and keep plant.robot",
      s.source, mismatch, designed_file));
}

}  // namespace

std::shared_ptr<const gait::GaitFile> scenarioGait(const Scenario& s) {
  return s.initial.gait.empty() ? nullptr : cachedGaitFile(s.initial.gait);
}

ControllerBuild buildController(const Scenario& s, const RunSetup& setup) {
  const controllers::ControllerType& type = scenarioControllerType(s);
  const controllers::Options options = resolveControllerOptions(s);
  const model::RobotDescription& believed_robot = *setup.believed_robot;
  const model::FiveLinkModel believed(model::applyMismatch(believed_robot.params, s.controller.mismatch));
  const model::FiveLinkModel& truth = setup.truth;
  const model::FiveLinkModel robot_nominal(setup.robot->params);
  const std::shared_ptr<const gait::GaitFile> gait = scenarioGait(s);
  if (gait) checkGaitRobot(s, *gait, believed_robot);
  const controllers::BuildInputs in{.believed = believed,
                                    .truth = truth,
                                    .robot = s.plant.robot,
                                    .robot_nominal = robot_nominal,
                                    .actuated_ankles = setup.robot->anklesActuated(),
                                    .gait_start = {.gait = gait ? &*gait : nullptr,
                                                   .zeta_scale = s.initial.zeta_scale},
                                    .initial = setup.start,
                                    .theta_where = s.initial.theta_where,
                                    .dtheta_where = s.initial.dtheta_where,
                                    .duration = s.stop.duration,
                                    .duration_where = s.stop.duration_where,
                                    .source = s.source,
                                    .options = options};
  try {
    return type.build(in);
  } catch (const controllers::BuildError& e) {
    throw ScenarioError(e.what());
  }
}

}  // namespace fivelink::harness
