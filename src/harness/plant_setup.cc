#include "harness/plant_setup.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/mjcf_robot_check.h"

namespace fivelink::harness {
namespace {

engine::Link linkOf(int k) {
  static const engine::Link links[5] = {engine::Link::kTorso, engine::Link::kLeftThigh, engine::Link::kLeftShank,
                                        engine::Link::kRightThigh, engine::Link::kRightShank};
  return links[k];
}

}  // namespace

engine::Plant buildPlant(const Scenario& s) {
  const std::string family = s.plant.contact == "hunt_crossley" ? "rigid" : s.plant.contact;
  engine::Plant plant = s.plant.mjcf.empty()
                            ? engine::Plant::fromRobot(model::loadRobot(s.plant.robot), family, s.name)
                            : engine::Plant(s.plant.mjcf, s.name);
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
  return plant;
}

double startGroundHeight(const Scenario& s) {
  if (s.plant.step.enabled && s.plant.step.height < 0 && s.initial.base_x < s.plant.step.x_start)
    return -s.plant.step.height;
  return 0.0;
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

model::FiveLinkModel truthModel(const Scenario& s) {
  if (s.plant.mjcf.empty())
    return model::FiveLinkModel(model::applyMismatch(model::namedParams(s.plant.robot), s.plant.scale));
  model::PhysicalParams p = engine::physicalParamsOfModel(engine::loadModelCopy(s.plant.mjcf).get(), s.plant.mjcf);
  const model::PhysicalParams robot = model::namedParams(s.plant.robot);
  p.name = robot.name + " (MJCF)";
  p.torso.length = std::max(robot.torso.length, p.torso.com);  // the torso's far end carries no joint: not in the dynamics
  return model::FiveLinkModel(model::applyMismatch(p, s.plant.scale));
}

model::FloatingState initialState(const Scenario& s, const engine::Plant& plant) {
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
  init.p_W_base = model::Vec2(s.initial.base_x, startGroundHeight(s) + plant.footRadius() - start_penetration);
  return init;
}

}  // namespace fivelink::harness
