#include "engine/hunt_crossley_ground.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

namespace fivelink::engine {
namespace {

using model::Vec2;

/// Nearest surface to a sphere centre c (world x, z): distance from c to the
/// surface along the outward normal n (negative inside a box).
struct Surface {
  double dist = 0.0;
  Vec2 normal{0.0, 1.0};
};

/// Axis-aligned box [x0, x1] × [z0, z1] in the x-z plane.
Surface boxSurface(const Vec2& c, double x0, double x1, double z0, double z1) {
  const double qx = c.x() - std::clamp(c.x(), x0, x1);
  const double qz = c.y() - std::clamp(c.y(), z0, z1);
  Surface s;
  const double d = std::hypot(qx, qz);
  if (d > 0.0) {
    s.dist = d;
    s.normal = Vec2(qx, qz) / d;
    return s;
  }
  // Inside: leave through the nearest of top, left and right faces.
  const double top = z1 - c.y(), left = c.x() - x0, right = x1 - c.x();
  if (top <= left && top <= right) {
    s.dist = -top;
    s.normal = Vec2(0.0, 1.0);
  } else if (left <= right) {
    s.dist = -left;
    s.normal = Vec2(-1.0, 0.0);
  } else {
    s.dist = -right;
    s.normal = Vec2(1.0, 0.0);
  }
  return s;
}

}  // namespace

HuntCrossleyGround::HuntCrossleyGround(Plant& plant, const HuntCrossleyParams& params,
                                       ForcePoint where)
    : params_(params), where_(where), bound_(plant.model()) {
  params_.validate();
  mjModel* m = plant.mutableModel();
  for (int leg = 0; leg < 2; ++leg) {
    const std::array<int, 2> g = plant.footGeoms(static_cast<model::Leg>(leg));
    for (int k = 0; k < 2; ++k) {
      Point& pt = points_[leg][k];
      pt.geom = g[k];
      if (g[k] < 0) continue;
      if (m->geom_type[g[k]] != mjGEOM_SPHERE) {
        throw std::runtime_error(fmt::format("{}: hunt_crossley: foot geom {} is not a sphere",
                                             plant.name(), g[k]));
      }
      pt.body = m->geom_bodyid[g[k]];
      radius_[leg][k] = m->geom_size[3 * g[k]];
      m->geom_contype[g[k]] = 0;
      m->geom_conaffinity[g[k]] = 0;
    }
    foot_body_[leg] = points_[leg][0].body;
    if (points_[leg][1].body >= 0 && points_[leg][1].body != foot_body_[leg])
      throw std::runtime_error(fmt::format("{}: hunt_crossley: the contact spheres of a foot must share one body",
                                           plant.name()));
  }
  plant.forward();  // refresh the contact list without the feet
}

void HuntCrossleyGround::reset() {
  for (auto& leg : points_) {
    for (Point& pt : leg) {
      const int g = pt.geom, b = pt.body;
      pt = Point{};
      pt.geom = g;
      pt.body = b;
    }
  }
  contacts_ = {};
  applied_ = {};
}

double HuntCrossleyGround::penetration(model::Leg leg) const {
  const FootContact& c = contacts_[static_cast<int>(leg)];
  return c.num_contacts > 0 ? std::max(0.0, -c.min_distance) : 0.0;
}

std::array<FootContact, 2> HuntCrossleyGround::apply(Plant& plant, double dt) {
  contacts_ = evaluate(plant, dt, true, points_);
  return contacts_;
}

std::array<FootContact, 2> HuntCrossleyGround::applyWithinStep(Plant& plant, double dt) {
  contacts_ = evaluate(plant, dt, true, points_, /*kinematics_current=*/true);
  return contacts_;
}

std::array<FootContact, 2> HuntCrossleyGround::stepOnce(Plant& plant) {
  plant.stepPositionVelocity();
  applyWithinStep(plant, plant.timestep());
  plant.stepAcceleration();
  return contacts_;
}

std::array<FootContact, 2> HuntCrossleyGround::measure(Plant& plant) const {
  std::array<std::array<Point, 2>, 2> scratch = points_;
  // dt → 0: ρ̄ = ρ and (ρ(t+dt) − ρ)/dt → ρ̇ = ẋ − (α1/β)|ẋ|ρ, to O(dt).
  return evaluate(plant, 1e-9, false, scratch);
}

std::array<FootContact, 2> HuntCrossleyGround::evaluate(
    Plant& plant, double dt, bool commit, std::array<std::array<Point, 2>, 2>& points,
    bool kinematics_current) const {
  if (plant.model() != bound_) {
    throw std::invalid_argument(fmt::format(
        "{}: HuntCrossleyGround::apply: plant is not the one this ground was bound to",
        plant.name()));
  }
  if (!(dt > 0.0 && std::isfinite(dt))) {
    throw std::invalid_argument(fmt::format("hunt_crossley: dt = {} outside (0, inf) s", dt));
  }
  const mjModel* m = plant.model();
  mjData* d = plant.mutableData();
  // Current kinematics and velocities (mj_step leaves xpos one step stale;
  // mj_step1 has just computed them).
  if (!kinematics_current) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
  }

  // Surfaces: the ground plane (possibly tilted) and the enabled step boxes (axis-aligned).
  const Vec2 ground_n = plant.groundNormal(), ground_p = plant.groundPoint();
  // This step's wrench per foot body, added to xfrc_applied in place of the
  // previous step's (other forces there, e.g. a push, are kept).
  std::array<std::array<mjtNum, 6>, 2> wrench{};
  std::array<FootContact, 2> out{};
  for (int leg = 0; leg < 2; ++leg) {
    FootContact& fc = out[leg];
    for (int k = 0; k < 2; ++k) {
      Point& pt = points[leg][k];
      if (pt.geom < 0) continue;
      const double r = radius_[leg][k];
      const mjtNum* c3 = d->geom_xpos + 3 * pt.geom;
      const Vec2 c(c3[0], c3[2]);
      Surface best{(c - ground_p).dot(ground_n), ground_n};
      for (int s = 0; s < plant.numSteps(); ++s) {
        const int g = plant.stepGeom(s);
        if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
        const mjtNum* p = m->geom_pos + 3 * g;
        const mjtNum* h = m->geom_size + 3 * g;
        const Surface b = boxSurface(c, p[0] - h[0], p[0] + h[0], p[2] - h[2], p[2] + h[2]);
        if (b.dist < best.dist) best = b;
      }
      const Vec2& n = best.normal;
      const Vec2 t(n.y(), -n.x());
      pt.gap = best.dist - r;
      pt.normal_W = n;
      // Velocity of the material point (rot:lin at the geom centre, world frame).
      mjtNum vel[6];
      mj_objectVelocity(m, d, mjOBJ_GEOM, pt.geom, vel, 0);
      mjtNum arm[3] = {0.0, 0.0, 0.0};  // p − c
      if (where_ == ForcePoint::kContactPoint) {
        arm[0] = -r * n.x();
        arm[2] = -r * n.y();
      }
      mjtNum w_x_arm[3];
      mju_cross(w_x_arm, vel, arm);
      const Vec2 v_p(vel[3] + w_x_arm[0], vel[5] + w_x_arm[2]);
      pt.point_W = c + Vec2(arm[0], arm[2]);
      pt.gap_rate = v_p.dot(n);
      pt.slip_velocity = v_p.dot(t);
      pt.force = huntCrossleyLuGre(params_, pt.gap, pt.gap_rate, pt.slip_velocity, dt, &pt.lugre);
      if (pt.gap >= 0.0) continue;
      const Vec2 f = pt.force.normal * n + pt.force.tangential * t;
      // Wrench at the body COM (xipos): force and (p − xipos) × F.
      const mjtNum f3[3] = {f.x(), 0.0, f.y()};
      const mjtNum* xi = d->xipos + 3 * pt.body;
      const mjtNum lever[3] = {pt.point_W.x() - xi[0], c3[1] + arm[1] - xi[1],
                               pt.point_W.y() - xi[2]};
      mjtNum tq[3];
      mju_cross(tq, lever, f3);
      for (int i = 0; i < 3; ++i) {
        wrench[leg][i] += f3[i];
        wrench[leg][3 + i] += tq[i];
      }
      fc.force_W += f;
      fc.contact_normal += pt.force.normal;
      fc.contact_tangential += std::abs(pt.force.tangential);
      fc.min_distance = fc.num_contacts == 0 ? pt.gap : std::min(fc.min_distance, pt.gap);
      ++fc.num_contacts;
    }
  }
  if (commit) {
    for (int leg = 0; leg < 2; ++leg) {
      const int body = foot_body_[leg];
      if (body < 0) continue;
      mjtNum* x = d->xfrc_applied + 6 * body;
      for (int i = 0; i < 6; ++i) {
        x[i] -= applied_[leg][i];
        x[i] += wrench[leg][i];
      }
      applied_[leg] = wrench[leg];
    }
  }
  return out;
}

std::array<FootContact, 2> HuntCrossleyGround::step(Plant& plant, int n) {
  for (int i = 0; i < n; ++i) stepOnce(plant);
  return contacts_;
}

}  // namespace fivelink::engine
