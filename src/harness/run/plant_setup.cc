#include "harness/run/plant_setup.h"

#include <algorithm>
#include <cmath>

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

/// `xml` with step boxes up to step<count - 1> (copies of its last step box
/// line, step<have - 1>): MuJoCo 2.2 cannot add geoms at run time.
std::string withBoxes(const Scenario& s, std::string xml, const std::string& source, int have, int count) {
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
  return xml;
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void buildTerrain(engine::Plant& plant, const TerrainPlan& terrain) {
  if (terrain.slope_angle) plant.setGroundPlane(*terrain.slope_angle, terrain.slope_x, terrain.ground_z);
  else if (terrain.ground_z != 0.0) plant.setGroundPlane(0.0, 0.0, terrain.ground_z);
  for (size_t i = 0; i < terrain.boxes.size(); ++i) {
    const TerrainBox& b = terrain.boxes[i];
    if (b.pitch != 0.0)
      plant.setSlopedBox(static_cast<int>(i), b.x_start, b.z_top, b.length, b.z_top - b.z_bottom, b.pitch);
    else
      plant.setBox(static_cast<int>(i), b.x_start, b.length, b.z_bottom, b.z_top);
  }
}

}  // namespace

engine::Plant loadPlant(const Scenario& s, const model::RobotDescription& robot, const TerrainPlan& terrain) {
  const std::string family = s.plant.contact == "hunt_crossley" ? "rigid" : s.plant.contact;
  const int boxes = static_cast<int>(terrain.boxes.size());
  if (boxes > engine::Plant::kMaxSteps)
    throw ScenarioError(fmt::format("{}: the terrain needs {} boxes, more than {}", s.source, boxes,
                                    engine::Plant::kMaxSteps));
  if (!s.plant.mjcf.empty()) {
    engine::Plant plant(s.plant.mjcf, s.name);
    if (boxes <= plant.numSteps()) return plant;
    const std::string xml = withBoxes(s, fileText(s.plant.mjcf), s.plant.mjcf, plant.numSteps(), boxes);
    const std::string label = fmt::format("{} + {} terrain boxes", s.plant.mjcf, boxes - plant.numSteps());
    // Relative asset paths would resolve from the working folder.
    return engine::Plant(engine::compileModelCopyFromText(xml, label), label, s.name);
  }
  // The generated MJCF, its text made once; with more boxes than it has, the
  // same text with the extra boxes (compiled once per process per box count).
  const std::string xml = engine::generateMjcf(robot, family);
  const std::string source = robot.path + "#" + family;
  engine::Plant plant(engine::compileModelCopyFromText(xml, source), source, s.name);
  if (boxes <= plant.numSteps()) return plant;
  const std::string label = fmt::format("{} + {} terrain boxes", source, boxes - plant.numSteps());
  return engine::Plant(engine::compileModelCopyFromText(withBoxes(s, xml, source, plant.numSteps(), boxes), label),
                       label, s.name);
}

void editPlant(engine::Plant& plant, const Scenario& s, const TerrainPlan& terrain) {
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
  if (!terrain.empty()) buildTerrain(plant, terrain);
}

double startGroundHeight(const Scenario& s, const TerrainPlan& terrain) {
  return terrain.empty() ? 0.0 : terrain.heightAt(s.initial.base_x);
}

std::vector<std::string> plantModelDifferences(const Scenario& s, const model::RobotDescription& robot,
                                               const engine::Plant& unedited) {
  std::vector<std::string> out;
  if (s.plant.mjcf.empty()) return out;
  // The MJCF as written: plant.scale edits are applied on top of both models alike.
  for (const auto& d : engine::compareModelWithRobot(unedited.model(), s.plant.mjcf, robot))
    out.push_back(fmt::format("{} {}: {} -> {}", d.link, d.quantity, d.robot, d.mjcf));
  return out;
}

model::FiveLinkModel truthModel(const Scenario& s, const model::PhysicalParams& robot, const engine::Plant& unedited) {
  if (s.plant.mjcf.empty()) return model::FiveLinkModel(model::applyMismatch(robot, s.plant.scale));
  model::PhysicalParams p = engine::physicalParamsOfModel(unedited.model(), s.plant.mjcf);
  p.name = robot.name + " (MJCF)";
  p.torso.length = std::max(robot.torso.length, p.torso.com);  // the torso's far end carries no joint: not in the dynamics
  return model::FiveLinkModel(model::applyMismatch(p, s.plant.scale));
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
