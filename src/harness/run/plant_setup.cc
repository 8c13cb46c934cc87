#include "harness/run/plant_setup.h"

#include <algorithm>
#include <cmath>

#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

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

/// The compiled model of a robot's generated MJCF (with `boxes` step boxes
/// when it has fewer), kept read-only until exit per robot description
/// object: the robot-file cache (model::loadRobotShared) gives one object per
/// file text, so an edited file is a new key. A run copies it
/// (engine::copyModelSharingTextures, bit for bit) instead of generating the
/// text and looking it up in the compiled-text cache again.
struct GeneratedModel {
  std::shared_ptr<const model::RobotDescription> robot;  ///< held: its address stays this entry's
  engine::ModelPtr model;  ///< a copy from engine::compileModelCopyFromText (shares its textures)
  std::string label;
};

const GeneratedModel& generatedModel(const Scenario& s, const std::shared_ptr<const model::RobotDescription>& robot,
                                     const std::string& family, int boxes) {
  struct Key {
    const model::RobotDescription* robot;
    std::string family;
    int boxes;  ///< 0: the MJCF's own boxes are enough
    bool operator<(const Key& o) const { return std::tie(robot, family, boxes) < std::tie(o.robot, o.family, o.boxes); }
  };
  static std::mutex mutex;
  static auto* kept = new std::map<Key, GeneratedModel>();   // lives until exit: copies point to its textures
  static auto* own_boxes = new std::map<Key, int>();          // the MJCF's own step boxes, per (robot, family)
  const Key base{robot.get(), family, 0};
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto have = own_boxes->find(base);
    if (have != own_boxes->end()) {
      const auto it = kept->find(boxes <= have->second ? base : Key{robot.get(), family, boxes});
      if (it != kept->end()) return it->second;  // entries are never removed
    }
  }
  const std::string xml = engine::generateMjcf(*robot, family);
  const std::string source = robot->path + "#" + family;
  engine::ModelPtr model = engine::compileModelCopyFromText(xml, source);
  const int have = engine::Plant(engine::copyModelSharingTextures(model.get()), source, s.name).numSteps();
  Key key = base;
  std::string label = source;
  if (boxes > have) {
    key.boxes = boxes;
    label = fmt::format("{} + {} terrain boxes", source, boxes - have);
    model = engine::compileModelCopyFromText(withBoxes(s, xml, source, have, boxes), label);
  }
  std::lock_guard<std::mutex> lock(mutex);
  (*own_boxes)[base] = have;
  auto [it, added] = kept->try_emplace(key, GeneratedModel{robot, std::move(model), label});
  return it->second;  // another thread's equal entry if it came first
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

engine::Plant loadPlant(const Scenario& s, const std::shared_ptr<const model::RobotDescription>& robot,
                        const TerrainPlan& terrain) {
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
  const GeneratedModel& g = generatedModel(s, robot, family, boxes);
  return engine::Plant(engine::copyModelSharingTextures(g.model.get()), g.label, s.name);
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
