#include "harness/run/plant_setup.h"

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "engine/mjcf_generator.h"
#include "engine/mjcf_robot_check.h"
#include "engine/mjcf_text_model.h"
#include "harness/disturbance/disturbance.h"

namespace fivelink::harness {
namespace {

engine::Link linkOf(int k) {
  static const engine::Link links[5] = {engine::Link::kTorso, engine::Link::kLeftThigh, engine::Link::kLeftShank,
                                        engine::Link::kRightThigh, engine::Link::kRightShank};
  return links[k];
}

/// The plant's MJCF with step boxes up to step<count - 1> (copies of its last
/// step box line), compiled from text: MuJoCo 2.2 cannot add geoms at run time.
engine::Plant plantWithBoxes(const Scenario& s, const model::RobotDescription& robot, const std::string& family,
                             int have, int count) {
  std::string xml, source = s.plant.mjcf;
  if (s.plant.mjcf.empty()) {
    xml = engine::generateMjcf(robot, family);
    source = robot.path + "#" + family;
  } else {
    std::ifstream in(s.plant.mjcf, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    xml = text.str();
  }
  const std::string last = fmt::format("name=\"step{}\"", have - 1);
  const size_t at = xml.find(last);
  if (have < 1 || at == std::string::npos)
    throw ScenarioError(fmt::format("{}: the terrain needs {} boxes, but '{}' has no step box to copy", s.source,
                                    count, source));
  const size_t begin = xml.rfind('\n', at) + 1, end = xml.find('\n', at);
  const std::string line = xml.substr(begin, end - begin);
  std::string extra;
  for (int k = have; k < count; ++k) {
    std::string copy = line;
    copy.replace(copy.find(last), last.size(), fmt::format("name=\"step{}\"", k));
    extra += "\n" + copy;
  }
  xml.insert(end, extra);
  const std::string label = fmt::format("{} + {} terrain boxes", source, count - have);
  // Relative asset paths (none in the generated plants) would resolve from the working folder.
  return engine::Plant(engine::compileModelFromText(xml, label), label, s.name);
}

void buildTerrain(engine::Plant& plant, const TerrainPlan& terrain, int first_box) {
  if (terrain.slope_angle) plant.setGroundPlane(*terrain.slope_angle, terrain.slope_x, terrain.ground_z);
  else if (terrain.ground_z != 0.0) plant.setGroundPlane(0.0, 0.0, terrain.ground_z);
  for (size_t i = 0; i < terrain.boxes.size(); ++i) {
    const TerrainBox& b = terrain.boxes[i];
    if (b.pitch != 0.0)
      plant.setSlopedBox(first_box + static_cast<int>(i), b.x_start, b.z_top, b.length, b.z_top - b.z_bottom, b.pitch);
    else
      plant.setBox(first_box + static_cast<int>(i), b.x_start, b.length, b.z_bottom, b.z_top);
  }
}

}  // namespace

engine::Plant buildPlant(const Scenario& s) {
  return buildPlant(s, model::loadRobot(s.plant.robot), terrainPlan(s.disturbances, s.initial.base_x));
}

engine::Plant buildPlant(const Scenario& s, const model::RobotDescription& robot, const TerrainPlan& terrain) {
  const std::string family = s.plant.contact == "hunt_crossley" ? "rigid" : s.plant.contact;
  const int first_box = s.plant.step.enabled ? 1 : 0;
  const int boxes = first_box + static_cast<int>(terrain.boxes.size());
  engine::Plant plant = s.plant.mjcf.empty()
                            ? engine::Plant::fromRobot(robot, family, s.name)
                            : engine::Plant(s.plant.mjcf, s.name);
  if (boxes > plant.numSteps()) {
    if (boxes > engine::Plant::kMaxSteps)
      throw ScenarioError(fmt::format("{}: the terrain needs {} boxes, more than {}", s.source, boxes,
                                      engine::Plant::kMaxSteps));
    plant = plantWithBoxes(s, robot, family, plant.numSteps(), boxes);
  }
  if (s.plant.timestep) plant.setTimestep(*s.plant.timestep);
  for (int k = 0; k < 5; ++k) {
    const model::LinkScale& f = s.plant.scale.link(k);
    if (f.mass != 1.0 || f.inertia != 1.0 || f.com != 1.0) plant.scaleLink(linkOf(k), f.mass, f.inertia, f.com);
  }
  if (s.plant.contact_stiffness || s.plant.contact_damping) {
    engine::ContactSoftness soft = plant.contactSoftness();
    if (s.plant.contact_stiffness) soft.solref[0] = -*s.plant.contact_stiffness;
    if (s.plant.contact_damping) soft.solref[1] = -*s.plant.contact_damping;
    if (soft.solref[0] > 0 && s.plant.contact_stiffness && !s.plant.contact_damping)
      throw ScenarioError(fmt::format("{}: plant.contact_stiffness needs plant.contact_damping too", s.source));
    plant.setContactSoftness(soft);
  }
  if (s.plant.friction) plant.setFriction(*s.plant.friction);
  if (s.plant.step.enabled) {
    if (s.plant.step.height > 0) {
      plant.setStep(0, s.plant.step.x_start, s.plant.step.length, s.plant.step.height);
    } else {
      const double h = -s.plant.step.height, platform = 20.0;
      plant.setStep(0, s.plant.step.x_start - platform, platform, h);
    }
  }
  if (!terrain.empty()) buildTerrain(plant, terrain, first_box);
  return plant;
}

double startGroundHeight(const Scenario& s) {
  return startGroundHeight(s, terrainPlan(s.disturbances, s.initial.base_x));
}

double startGroundHeight(const Scenario& s, const TerrainPlan& terrain) {
  double h = 0.0;
  if (s.plant.step.enabled && s.plant.step.height < 0 && s.initial.base_x < s.plant.step.x_start)
    h = -s.plant.step.height;
  if (!terrain.empty()) h = h > 0.0 ? std::max(h, terrain.heightAt(s.initial.base_x)) : terrain.heightAt(s.initial.base_x);
  return h;
}

std::vector<std::string> plantModelDifferences(const Scenario& s) {
  std::vector<std::string> out;
  if (s.plant.mjcf.empty()) return out;
  const model::RobotDescription robot = model::loadRobot(s.plant.robot);
  // The MJCF as written: plant.scale edits are applied on top of both models alike.
  const engine::ModelPtr m = engine::loadModelCopy(s.plant.mjcf);
  for (const auto& d : engine::compareModelWithRobot(m.get(), s.plant.mjcf, robot))
    out.push_back(fmt::format("{} {}: {} -> {}", d.link, d.quantity, d.robot, d.mjcf));
  return out;
}

model::FiveLinkModel truthModel(const Scenario& s) { return truthModel(s, model::namedParams(s.plant.robot)); }

model::FiveLinkModel truthModel(const Scenario& s, const model::PhysicalParams& robot) {
  if (s.plant.mjcf.empty()) return model::FiveLinkModel(model::applyMismatch(robot, s.plant.scale));
  model::PhysicalParams p = engine::physicalParamsOfModel(engine::loadModelCopy(s.plant.mjcf).get(), s.plant.mjcf);
  p.name = robot.name + " (MJCF)";
  p.torso.length = std::max(robot.torso.length, p.torso.com);  // the torso's far end carries no joint: not in the dynamics
  return model::FiveLinkModel(model::applyMismatch(p, s.plant.scale));
}

model::FloatingState initialState(const Scenario& s, const engine::Plant& plant) {
  return initialState(s, plant, terrainPlan(s.disturbances, s.initial.base_x));
}

model::FloatingState initialState(const Scenario& s, const engine::Plant& plant, const TerrainPlan& terrain) {
  model::FloatingState init;
  init.stance = s.initial.stance == "left" ? model::Leg::kLeft : model::Leg::kRight;
  init.theta = s.initial.theta;
  init.dtheta = s.initial.dtheta;
  double start_penetration = 0.0;
  if (s.plant.contact == "hunt_crossley") {
    int spheres = 0;
    for (int g : plant.footGeoms(init.stance)) spheres += g >= 0 ? 1 : 0;
    start_penetration = std::pow(plant.totalMass() * 9.81 / (std::max(spheres, 1) * s.plant.hunt_crossley.k_v),
                                 1.0 / s.plant.hunt_crossley.n);
  }
  // On a slope the sphere centre (the foot tip) sits r / cos(angle) above the plane.
  const double lift = terrain.empty() ? plant.footRadius()
                                      : plant.footRadius() / std::cos(terrain.angleAt(s.initial.base_x));
  init.p_W_base = model::Vec2(s.initial.base_x, startGroundHeight(s, terrain) + lift - start_penetration);
  return init;
}

}  // namespace fivelink::harness
