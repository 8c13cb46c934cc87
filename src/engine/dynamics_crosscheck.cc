#include "engine/dynamics_crosscheck.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <mujoco/mujoco.h>

namespace fivelink::engine {
namespace {

using model::Leg;
using model::Mat7;
using model::Vec2;
using model::Vec5;
using model::Vec7;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

Plant preparedForCrossCheck(const Plant& plant) {
  Plant p(plant);
  p.setContactsEnabled(false);
  mjModel* m = p.mutableModel();
  if (p.hasAnkles()) {
    for (const char* foot : {"l_foot", "r_foot"}) {
      const int b = mj_name2id(m, mjOBJ_BODY, foot);
      if (b < 0) throw std::runtime_error(fmt::format("{}: no body '{}'", p.path(), foot));
      m->body_mass[b] = 0.0;
      for (int r = 0; r < 3; ++r) m->body_inertia[3 * b + r] = 0.0;
      const int j = mj_name2id(m, mjOBJ_JOINT, foot[0] == 'l' ? "l_ankle" : "r_ankle");
      m->dof_armature[m->jnt_dofadr[j]] = 1.0;
    }
  }
  // No passive joint forces of any kind may enter the comparison.
  for (int i = 0; i < m->nv; ++i) {
    if (m->dof_damping[i] != 0.0 || m->dof_frictionloss[i] != 0.0) {
      throw std::runtime_error(fmt::format("{}: dof {} has damping/frictionloss", p.path(), i));
    }
  }
  return p;
}

namespace {

// MuJoCo dof index of each row of f(q_a): x, z, pitch, s_hip, s_knee, w_hip, w_knee.
std::array<int, 7> bodyDofs(const mjModel* m, Leg stance) {
  const char* s = stance == Leg::kLeft ? "l_" : "r_";
  const char* w = stance == Leg::kLeft ? "r_" : "l_";
  const std::array<std::string, 7> names{"root_x",           "root_z",
                                         "root_pitch",       std::string(s) + "hip",
                                         std::string(s) + "knee", std::string(w) + "hip",
                                         std::string(w) + "knee"};
  std::array<int, 7> out{};
  for (int r = 0; r < 7; ++r) out[r] = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, names[r].c_str())];
  return out;
}

}  // namespace

double CrossCheckErrors::max() const { return std::max({mass_matrix, bias, acceleration}); }

DynamicsCrossCheck::DynamicsCrossCheck(const Plant& plant, const model::PhysicalParams& analytic)
    : plant_(preparedForCrossCheck(plant)), model_(analytic) {
  const double g_mj = -plant_.model()->opt.gravity[2];
  if (std::abs(g_mj - analytic.gravity) > 1e-12 || plant_.model()->opt.gravity[0] != 0.0) {
    throw std::invalid_argument(fmt::format(
        "{}: MuJoCo gravity {} m/s^2 differs from parameter set '{}' gravity {} m/s^2",
        plant_.path(), g_mj, analytic.name, analytic.gravity));
  }
}

EngineDynamics DynamicsCrossCheck::engine(const model::FloatingState& s, const Vec5& tau) {
  const mjModel* m = plant_.model();
  mjData* d = plant_.mutableData();
  const int nv = m->nv;
  const int si = static_cast<int>(s.stance);
  plant_.setState(s);
  // Ankle rates do not enter f(q_a); with massless feet they are irrelevant, zero them.
  if (plant_.hasAnkles()) {
    for (const char* a : {"l_ankle", "r_ankle"}) {
      d->qvel[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, a)]] = 0.0;
    }
  }
  plant_.zeroCtrl();
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  plant_.setSwingAnkleGains(0.0, 0.0);
  plant_.setJointTorques(s.stance, tau);
  if (plant_.hasAnkles()) {
    d->ctrl[plant_.actuatorId(si == 0 ? "l_ankle" : "r_ankle")] = 0.0;
    // Grounded-foot reaction of the stance ankle torque: couple −τ0 about +y.
    const int shank = plant_.bodyId(si == 0 ? Link::kLeftShank : Link::kRightShank);
    d->xfrc_applied[6 * shank + 4] = -tau(0);
  }
  mj_forward(m, d);
  const WarningReport w = readWarnings(d);
  if (w.any()) {
    throw std::runtime_error(fmt::format("{}: MuJoCo warnings: {}", plant_.path(), w.describe()));
  }

  MatX M_full(nv, nv);
  mj_fullM(m, M_full.data(), d->qM);
  const std::array<int, 7> dof = bodyDofs(m, s.stance);
  Mat7 Mm;
  Vec7 hm, qddm;
  for (int r = 0; r < 7; ++r) {
    hm(r) = d->qfrc_bias[dof[r]];
    qddm(r) = d->qacc[dof[r]];
    for (int c = 0; c < 7; ++c) Mm(r, c) = M_full(dof[r], dof[c]);
  }
  // Foot DOFs must be decoupled for the 7×7 restriction to be exact.
  for (int i = 0; i < nv; ++i) {
    if (std::find(dof.begin(), dof.end(), i) != dof.end()) continue;
    for (int r = 0; r < 7; ++r) {
      if (M_full(i, dof[r]) != 0.0) {
        throw std::runtime_error(fmt::format("{}: foot dof {} couples to the body", plant_.path(), i));
      }
    }
  }

  const Vec5& th = s.theta;
  const Vec5& dth = s.dtheta;
  const double l1 = plant_.shankLength(s.stance), l2 = plant_.thighLength(s.stance);
  Mat7 J = Mat7::Zero();
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  J(0, 2) = l1 * std::cos(th(0));
  J(0, 3) = l2 * std::cos(th(1));
  J(1, 2) = -l1 * std::sin(th(0));
  J(1, 3) = -l2 * std::sin(th(1));
  J(2, 4) = 1.0;                   // θ3
  J(3, 3) = 1.0;  J(3, 4) = -1.0;  // s_hip = θ2 − θ3
  J(4, 2) = 1.0;  J(4, 3) = -1.0;  // s_knee = θ1 − θ2
  J(5, 5) = 1.0;  J(5, 4) = -1.0;  // w_hip = θ4 − θ3 − π
  J(6, 6) = 1.0;  J(6, 5) = -1.0;  // w_knee = θ5 − θ4
  Vec7 Jdqd = Vec7::Zero();
  Jdqd(0) = -l1 * std::sin(th(0)) * dth(0) * dth(0) - l2 * std::sin(th(1)) * dth(1) * dth(1);
  Jdqd(1) = -l1 * std::cos(th(0)) * dth(0) * dth(0) - l2 * std::cos(th(1)) * dth(1) * dth(1);

  EngineDynamics out;
  out.M = J.transpose() * Mm * J;
  out.h = J.transpose() * (hm + Mm * Jdqd);
  out.qdd = J.partialPivLu().solve(qddm - Jdqd);
  return out;
}

EngineDynamics DynamicsCrossCheck::analytic(const model::FloatingState& s, const Vec5& tau) const {
  const model::FloatingModel& fm = model_.floating(s.stance);
  EngineDynamics out;
  out.M = fm.massMatrix(s.theta);
  out.h = fm.bias(s.theta, s.dtheta);
  Vec7 Q = Vec7::Zero();
  Q.tail<5>() = model::jointTorqueMap() * tau;
  out.qdd = fm.forwardDynamics(s, Q);
  return out;
}

CrossCheckErrors DynamicsCrossCheck::compare(const model::FloatingState& s, const Vec5& tau) {
  const EngineDynamics e = engine(s, tau);
  const EngineDynamics a = analytic(s, tau);
  CrossCheckErrors err;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      const double scale = std::sqrt(a.M(i, i) * a.M(j, j));
      err.mass_matrix = std::max(err.mass_matrix, std::abs(a.M(i, j) - e.M(i, j)) / scale);
    }
  }
  err.bias = (a.h - e.h).norm() / e.h.norm();
  err.acceleration = (a.qdd - e.qdd).norm() / e.qdd.norm();
  if (!std::isfinite(err.max())) err.mass_matrix = err.bias = err.acceleration = INFINITY;
  return err;
}

model::FloatingState randomCheckState(std::mt19937_64& rng, Leg stance) {
  std::uniform_real_distribution<double> ang(-0.6, 0.6), rate(-3.0, 3.0), unit(-1.0, 1.0);
  const double pi = 3.14159265358979323846;
  const Vec5 nominal(0.1, -0.1, 0.0, pi + 0.2, pi - 0.1);
  model::FloatingState s;
  s.stance = stance;
  for (int i = 0; i < 5; ++i) {
    s.theta(i) = nominal(i) + ang(rng);
    s.dtheta(i) = rate(rng);
  }
  s.p_W_base = Vec2(unit(rng), 0.1 * unit(rng));
  s.v_W_base = Vec2(unit(rng), unit(rng));
  return s;
}

Vec5 randomCheckTorques(std::mt19937_64& rng, bool with_ankle) {
  std::uniform_real_distribution<double> joint(-50.0, 50.0), ankle(-20.0, 20.0);
  Vec5 tau;
  tau(0) = with_ankle ? ankle(rng) : 0.0;
  for (int i = 1; i < 5; ++i) tau(i) = joint(rng);
  return tau;
}

CrossCheckReport runDynamicsCrossCheck(const std::string& params_name, int samples,
                                       std::uint64_t seed,
                                       const model::PhysicalParams* analytic_override,
                                       const std::string& mjcf_path) {
  if (samples < 1 || samples > 1000000) {
    throw std::invalid_argument(
        fmt::format("check-dynamics: --samples {} outside [1, 1000000]", samples));
  }
  const model::PhysicalParams params =
      analytic_override ? *analytic_override : model::namedParams(params_name);
  const Plant plant = mjcf_path.empty() ? Plant::fromNamed(params_name, "rigid") : Plant(mjcf_path);
  DynamicsCrossCheck check(plant, params);
  std::mt19937_64 rng(seed);
  CrossCheckReport report;
  report.model = params_name;
  report.mjcf = mjcf_path;
  report.samples = samples;
  report.seed = seed;
  for (int k = 0; k < samples; ++k) {
    const Leg stance = k % 2 == 0 ? Leg::kLeft : Leg::kRight;
    const model::FloatingState s = randomCheckState(rng, stance);
    const Vec5 tau = randomCheckTorques(rng, plant.hasAnkles());
    const CrossCheckErrors e = check.compare(s, tau);
    report.max.mass_matrix = std::max(report.max.mass_matrix, e.mass_matrix);
    report.max.bias = std::max(report.max.bias, e.bias);
    report.max.acceleration = std::max(report.max.acceleration, e.acceleration);
  }
  return report;
}

}  // namespace fivelink::engine
