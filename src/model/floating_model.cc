#include "model/floating_model.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace fivelink::model {
namespace {
// Link COM positions (relative to the base foot) and velocities (relative to
// the base-foot velocity), chain order.
void linkComStates(const ChainModel& chain, const Vec5& th, const Vec5& dth,
                   std::array<Vec2, 5>& r, std::array<Vec2, 5>& v) {
  const auto& l = chain.params().l;
  const auto& d = chain.params().d;
  auto dir = [&](int i) { return Vec2(std::sin(th(i)), std::cos(th(i))); };
  auto ddir = [&](int i) -> Vec2 { return Vec2(std::cos(th(i)), -std::sin(th(i))) * dth(i); };
  const Vec2 knee = l[0] * dir(0), dknee = l[0] * ddir(0);
  const Vec2 hip = knee + l[1] * dir(1), dhip = dknee + l[1] * ddir(1);
  const Vec2 kneesw = hip + l[3] * dir(3), dkneesw = dhip + l[3] * ddir(3);
  const std::array<Vec2, 5> prox{Vec2::Zero(), knee, hip, hip, kneesw};
  const std::array<Vec2, 5> dprox{Vec2::Zero(), dknee, dhip, dhip, dkneesw};
  for (int i = 0; i < 5; ++i) {
    r[i] = prox[i] + d[i] * dir(i);
    v[i] = dprox[i] + d[i] * ddir(i);
  }
}
}  // namespace

Mat7 FloatingModel::massMatrix(const Vec5& th) const {
  const ChainModel& ch = *chain_;
  Mat7 M = Mat7::Zero();
  M(0, 0) = M(1, 1) = ch.totalMass();
  for (int i = 0; i < 5; ++i) {
    const double ax = ch.c()(i) * std::cos(th(i));
    const double ay = -ch.c()(i) * std::sin(th(i));
    M(0, 2 + i) = M(2 + i, 0) = ax;
    M(1, 2 + i) = M(2 + i, 1) = ay;
  }
  M.bottomRightCorner<5, 5>() = ch.massMatrix(th);
  return M;
}

Vec7 FloatingModel::bias(const Vec5& th, const Vec5& dth) const {
  const ChainModel& ch = *chain_;
  Vec7 h;
  // Translational rows: d/dt(A θ̇) = Ȧ θ̇, plus the total weight.
  h.head<2>() = ch.totalMass() * ch.comJdotQdot(th, dth);
  h(1) += ch.totalMass() * ch.params().gravity;
  h.tail<5>() = ch.coriolis(th, dth) + ch.gravityVector(th);
  return h;
}

Vec7 FloatingModel::forwardDynamics(const FloatingState& s, const Vec7& Q) const {
  return massMatrix(s.theta).llt().solve(Q - bias(s.theta, s.dtheta));
}

Mat27 FloatingModel::swingFootJacobian(const Vec5& th) const {
  Mat27 J;
  J.leftCols<2>().setIdentity();
  J.rightCols<5>() = chain_->swingFootJacobian(th);
  return J;
}

Vec2 FloatingModel::swingFootPosition(const FloatingState& s) const {
  return s.p_W_base + chain_->swingFoot(s.theta);
}

Vec2 FloatingModel::swingFootVelocity(const FloatingState& s) const {
  return s.v_W_base + chain_->swingFootJacobian(s.theta) * s.dtheta;
}

Vec2 FloatingModel::comPosition(const FloatingState& s) const {
  return s.p_W_base + chain_->com(s.theta);
}

Vec2 FloatingModel::comVelocity(const FloatingState& s) const {
  return s.v_W_base + chain_->comJacobian(s.theta) * s.dtheta;
}

// L_P (clockwise positive) = Σ_i [ I_i θ̇_i + m_i ((r_i − P) ×_cw v_i) ],
// a ×_cw b = a_y b_x − a_x b_y (the negative of the planar cross product,
// because θ grows clockwise in the x-forward, y-up view).
double FloatingModel::angularMomentumAbout(const FloatingState& s, const Vec2& p_W) const {
  std::array<Vec2, 5> r, v;
  linkComStates(*chain_, s.theta, s.dtheta, r, v);
  const auto& prm = chain_->params();
  double L = 0.0;
  for (int i = 0; i < 5; ++i) {
    const Vec2 rel = s.p_W_base + r[i] - p_W;
    const Vec2 vel = s.v_W_base + v[i];
    L += prm.I[i] * s.dtheta(i) + prm.m[i] * (rel.y() * vel.x() - rel.x() * vel.y());
  }
  return L;
}

double FloatingModel::kineticEnergy(const FloatingState& s) const {
  const Vec7 v = s.v();
  return 0.5 * v.dot(massMatrix(s.theta) * v);
}

double FloatingModel::potentialEnergyWorld(const FloatingState& s) const {
  const ChainModel& ch = *chain_;
  return ch.potentialEnergy(s.theta) + ch.totalMass() * ch.params().gravity * s.p_W_base.y();
}

}  // namespace fivelink::model
