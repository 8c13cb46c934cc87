#include "harness/plant_setup.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fivelink::harness {
namespace {

engine::Link linkOf(int k) {
  static const engine::Link links[5] = {engine::Link::kTorso, engine::Link::kLeftThigh, engine::Link::kLeftShank,
                                        engine::Link::kRightThigh, engine::Link::kRightShank};
  return links[k];
}

}  // namespace

engine::Plant buildPlant(const Scenario& s) {
  engine::Plant plant(s.plant.mjcf, s.name);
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

model::FiveLinkModel truthModel(const Scenario& s) {
  return model::FiveLinkModel(model::applyMismatch(model::namedParams(s.plant.params), s.plant.scale));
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
