#include "engine/mjcf_robot_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

namespace fivelink::engine {
namespace {

int need(const mjModel* m, mjtObj type, const std::string& name, const std::string& label) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error(fmt::format("MJCF '{}': missing '{}' (engine/plant.h naming)", label, name));
  return id;
}

/// Inertia about the body's COM about the world y axis (the planar axis):
/// e_y' R diag(I) R' e_y with R = body_iquat (the bodies are unrotated at qpos0 in the x-z plane).
double planarInertia(const mjModel* m, int b) {
  mjtNum R[9];
  mju_quat2Mat(R, m->body_iquat + 4 * b);
  double I = 0.0;
  for (int k = 0; k < 3; ++k) I += R[3 + k] * R[3 + k] * m->body_inertia[3 * b + k];
  return I;
}

struct LinkData {
  double mass, inertia, com_z, com_x;
};
LinkData linkData(const mjModel* m, int b) {
  return {m->body_mass[b], planarInertia(m, b), m->body_ipos[3 * b + 2], m->body_ipos[3 * b + 0]};
}

}  // namespace

double ModelDifference::relative() const { return std::abs(mjcf - robot) / std::max(std::abs(robot), 1e-12); }

model::PhysicalParams physicalParamsOfModel(const mjModel* m, const std::string& label) {
  model::PhysicalParams p;
  p.name = label;
  p.gravity = -m->opt.gravity[2];
  const LinkData torso = linkData(m, need(m, mjOBJ_BODY, "torso", label));
  p.torso.mass = torso.mass;
  p.torso.inertia = torso.inertia;
  p.torso.com = torso.com_z;  // from the hip, up the torso
  const char* prefix[2] = {"l_", "r_"};
  double torso_top = 0.0;
  const int tg = mj_name2id(m, mjOBJ_GEOM, "torso");
  if (tg >= 0 && m->geom_type[tg] == mjGEOM_CAPSULE) torso_top = m->geom_pos[3 * tg + 2] + m->geom_size[3 * tg + 1];
  p.torso.length = torso_top > 0 ? torso_top : std::max(2.0 * torso.com_z, 1e-3);
  for (int k = 0; k < 2; ++k) {
    const std::string pre = prefix[k];
    const int thigh = need(m, mjOBJ_BODY, pre + "thigh", label);
    const int shank = need(m, mjOBJ_BODY, pre + "shank", label);
    const int tip = need(m, mjOBJ_SITE, pre + "foot_tip", label);
    model::LegParams& leg = p.leg[k];
    leg.thigh.length = std::hypot(m->body_pos[3 * shank + 0], m->body_pos[3 * shank + 2]);
    leg.shank.length = std::hypot(m->site_pos[3 * tip + 0], m->site_pos[3 * tip + 2]);
    const LinkData t = linkData(m, thigh), s = linkData(m, shank);
    leg.thigh.mass = t.mass;
    leg.thigh.inertia = t.inertia;
    leg.thigh.com = leg.thigh.length + t.com_z;  // ipos z < 0 below the hip; from the knee
    leg.shank.mass = s.mass;
    leg.shank.inertia = s.inertia;
    leg.shank.com = leg.shank.length + s.com_z;  // from the ankle
  }
  return p;
}

std::vector<ModelDifference> compareModelWithRobot(const mjModel* m, const std::string& label,
                                                   const model::RobotDescription& robot, double rel_tol) {
  std::vector<ModelDifference> out;
  auto cmp = [&](const std::string& link, const std::string& q, double want, double got) {
    const ModelDifference d{link, q, want, got};
    if (!(d.relative() <= rel_tol) && !(std::abs(got - want) <= 1e-12)) out.push_back(d);
  };
  const model::PhysicalParams mj = physicalParamsOfModel(m, label);
  const model::PhysicalParams& rp = robot.params;
  cmp("world", "gravity", rp.gravity, mj.gravity);
  auto link = [&](const std::string& name, const model::LinkParams& want, const model::LinkParams& got, int body,
                  bool check_length) {
    cmp(name, "mass", want.mass, got.mass);
    cmp(name, "inertia", want.inertia, got.inertia);
    if (check_length) cmp(name, "length", want.length, got.length);
    cmp(name, "com", want.com, got.com);
    cmp(name, "com_x", 0.0, m->body_ipos[3 * body + 0]);
  };
  link("torso", rp.torso, mj.torso, need(m, mjOBJ_BODY, "torso", label), false);
  const char* prefix[2] = {"l_", "r_"};
  for (int k = 0; k < 2; ++k) {
    const std::string pre = prefix[k];
    link(pre + "thigh", rp.leg[k].thigh, mj.leg[k].thigh, need(m, mjOBJ_BODY, pre + "thigh", label), true);
    link(pre + "shank", rp.leg[k].shank, mj.leg[k].shank, need(m, mjOBJ_BODY, pre + "shank", label), true);
    const int foot_body = mj_name2id(m, mjOBJ_BODY, (pre + "foot").c_str());
    const bool flat = robot.foot.type == model::FootType::kFlat;
    cmp(pre + "foot", "flat_foot_body", flat ? 1.0 : 0.0, foot_body >= 0 ? 1.0 : 0.0);
    const int g = mj_name2id(m, mjOBJ_GEOM, (pre + (flat ? "heel" : "foot")).c_str());
    if (g >= 0) cmp(pre + "foot", "radius", robot.foot.radius, m->geom_size[3 * g]);
    if (flat && foot_body >= 0) {
      cmp(pre + "foot", "mass", robot.foot.mass, m->body_mass[foot_body]);
      cmp(pre + "foot", "inertia", robot.foot.inertia[1], planarInertia(m, foot_body));
      cmp(pre + "foot", "com", robot.foot.com, m->body_ipos[3 * foot_body + 0]);
    }
  }
  return out;
}

}  // namespace fivelink::engine
