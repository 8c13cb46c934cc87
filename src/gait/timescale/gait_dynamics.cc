#include "gait/timescale/gait_dynamics.h"

#include <cmath>

#include <Eigen/LU>

#include "model/impact.h"

namespace fivelink::gait {

GaitDynamics::GaitDynamics(const model::FiveLinkModel& model, const TimeScaleTrajectory& traj,
                           model::Leg stance)
    : model_(&model), chain_(&model.chain(stance)), traj_(traj), stance_(stance) {
  const model::Mat5 S = model::jointTorqueMap();
  s14_ = S.rightCols<4>();
  s14_pinv_ = (s14_.transpose() * s14_).inverse() * s14_.transpose();
}

GaitGeometry GaitDynamics::geometry(double s) const {
  GaitGeometry g;
  g.s = s;
  g.traj = traj_.eval(s);
  const Vec5& q = g.traj.q;
  const model::Mat5 D = chain_->massMatrix(q);
  g.phi1 = chain_->gravityVector(q).sum();
  g.bdq = (D * g.traj.dq).sum();
  g.bddq = (D * g.traj.ddq).sum();
  g.bcq = chain_->coriolis(q, g.traj.dq).sum();
  g.swing_foot = chain_->swingFoot(q);
  return g;
}

GaitPoint GaitDynamics::point(const GaitGeometry& g, double sdot_sq) const {
  GaitPoint p;
  const Vec5& q = g.traj.q;
  const Vec5& dq = g.traj.dq;
  p.sdot_sq = sdot_sq;
  // Seed eq. (27) with C(q, q'ṡ)q'ṡ = ṡ² C(q, q')q'.
  p.sddot = (-g.bcq * sdot_sq - g.phi1 - g.bddq * sdot_sq) / g.bdq;
  p.ddtheta = g.traj.ddq * sdot_sq + dq * p.sddot;
  const model::Mat5 D = chain_->massMatrix(q);
  // Seed eq. (33) in generalised form: τ_gen = D θ̈ + C(q,θ̇)θ̇ + G.
  p.tau_gen = D * p.ddtheta + chain_->coriolis(q, dq) * sdot_sq + chain_->gravityVector(q);
  p.u = s14_pinv_ * p.tau_gen;
  // Seed eqs. (23)–(29): F = m_t (ẍ_G, ÿ_G + g), a_G = J_G θ̈ + J̇_G θ̇.
  const Vec2 a_G = chain_->comJacobian(q) * p.ddtheta + chain_->comJdotQdot(q, dq) * sdot_sq;
  const double m = chain_->totalMass();
  p.force = m * (a_G + Vec2(0.0, chain_->params().gravity));
  p.power_per_s = dq.dot(p.tau_gen);
  const Eigen::Vector4d omega = s14_.transpose() * dq;
  p.actuator_power_per_s = (omega.array() * p.u.array()).abs().sum();
  return p;
}

double GaitDynamics::phi2Integrand(double s) const {
  const TrajectoryPoint t = traj_.eval(s);
  const double phi1 = chain_->gravityVector(t.q).sum();
  const double bdq = (chain_->massMatrix(t.q) * t.dq).sum();
  return 2.0 * phi1 * bdq;
}

Vec5 GaitDynamics::impactVelocityPerSdot() const {
  model::FloatingState pre;
  pre.stance = stance_;
  pre.theta = traj_.q(1.0);
  pre.dtheta = traj_.dq(1.0);
  return model::rigidImpact(pre, *model_).post.dtheta;
}

double GaitDynamics::deltaZeta() const {
  model::FloatingState pre;
  pre.stance = stance_;
  pre.theta = traj_.q(1.0);
  pre.dtheta = traj_.dq(1.0);
  const model::ImpactResult r = model::rigidImpact(pre, *model_);
  const double zeta_plus = model_->chain(r.post.stance).zeta(r.post.theta, r.post.dtheta);
  const double zeta_minus = chain_->zeta(pre.theta, pre.dtheta);
  return zeta_plus / zeta_minus;
}

Eigen::Vector4d GaitDynamics::actuatorFromGeneralised(const Vec5& tau_gen) const {
  return s14_pinv_ * tau_gen;
}

}  // namespace fivelink::gait
