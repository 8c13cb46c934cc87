#include "model/chain_model.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace fivelink::model {
namespace {
// a_i of the seed 000 Appendix: 0 for the torso (link 3), which has no
// descendants because the swing leg hangs from the hip (end of link 2).
constexpr std::array<double, 5> kA{1.0, 1.0, 0.0, 1.0, 1.0};
// Chain ancestry: link j's proximal joint position depends on link i's angle.
// Link 1, 2 are ancestors of all later links; link 4 of link 5; torso of none.
constexpr bool isAncestor(int i, int j) {
  if (i == j) return false;
  if (i == 0) return j > 0;
  if (i == 1) return j > 1;
  if (i == 3) return j == 4;
  return false;
}
}  // namespace

ChainModel::ChainModel(const ChainParams& prm) : params_(prm) {
  const auto& m = prm.m;
  const auto& l = prm.l;
  const auto& d = prm.d;
  m_total_ = 0.0;
  for (double mi : m) m_total_ += mi;
  // Mass hanging beyond link i (Σ_{k>i} m_k in the Appendix, the subtree).
  std::array<double, 5> beyond{};
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 5; ++k)
      if (isAncestor(i, k)) beyond[i] += m[k];
  // p_ij, seed 000 (A1); the a_i a_j Σ_{k>j} m_k term is the subtree of j,
  // nonzero only when j is itself a non-leaf descendant of i.
  for (int i = 0; i < 5; ++i) {
    p_(i, i) = prm.I[i] + m[i] * d[i] * d[i] + kA[i] * beyond[i] * l[i] * l[i];
    for (int j = i + 1; j < 5; ++j) {
      double pij = 0.0;
      if (isAncestor(i, j)) pij = kA[i] * (m[j] * d[j] * l[i] + kA[j] * beyond[j] * l[i] * l[j]);
      p_(i, j) = pij;
      p_(j, i) = pij;
    }
    c_(i) = m[i] * d[i] + kA[i] * beyond[i] * l[i];
    g_(i) = c_(i) * prm.gravity;  // g_i of (A3)
  }
}

ChainKinematics ChainModel::kinematics(const Vec5& th) const {
  const auto& l = params_.l;
  const auto& d = params_.d;
  auto dir = [&](int i) { return Vec2(std::sin(th(i)), std::cos(th(i))); };
  ChainKinematics k;
  k.knee_stance = l[0] * dir(0);
  k.hip = k.knee_stance + l[1] * dir(1);
  k.torso_top = k.hip + l[2] * dir(2);
  k.knee_swing = k.hip + l[3] * dir(3);
  k.foot_swing = k.knee_swing + l[4] * dir(4);
  const std::array<Vec2, 5> proximal{Vec2::Zero(), k.knee_stance, k.hip, k.hip, k.knee_swing};
  k.com_total.setZero();
  for (int i = 0; i < 5; ++i) {
    k.com[i] = proximal[i] + d[i] * dir(i);
    k.com_total += params_.m[i] * k.com[i];
  }
  k.com_total /= m_total_;
  return k;
}

Vec2 ChainModel::hip(const Vec5& th) const {
  const auto& l = params_.l;
  return Vec2(l[0] * std::sin(th(0)) + l[1] * std::sin(th(1)),
              l[0] * std::cos(th(0)) + l[1] * std::cos(th(1)));
}

Vec2 ChainModel::swingFoot(const Vec5& th) const {
  Vec2 p = hip(th);
  for (int i : {3, 4}) p += params_.l[i] * Vec2(std::sin(th(i)), std::cos(th(i)));
  return p;
}

Mat25 ChainModel::swingFootJacobian(const Vec5& th) const {
  Mat25 J = Mat25::Zero();
  for (int i : {0, 1, 3, 4}) {
    J(0, i) = params_.l[i] * std::cos(th(i));
    J(1, i) = -params_.l[i] * std::sin(th(i));
  }
  return J;
}

Vec2 ChainModel::swingFootJdotQdot(const Vec5& th, const Vec5& dth) const {
  Vec2 a = Vec2::Zero();
  for (int i : {0, 1, 3, 4}) {
    const double w2 = dth(i) * dth(i);
    a(0) -= params_.l[i] * std::sin(th(i)) * w2;
    a(1) -= params_.l[i] * std::cos(th(i)) * w2;
  }
  return a;
}

// m_t r_G = Σ_i c_i (sin θ_i, cos θ_i): each link angle carries the first
// mass moment of its own COM plus everything hanging beyond it.
Vec2 ChainModel::com(const Vec5& th) const {
  Vec2 r = Vec2::Zero();
  for (int i = 0; i < 5; ++i) r += c_(i) * Vec2(std::sin(th(i)), std::cos(th(i)));
  return r / m_total_;
}

Mat25 ChainModel::comJacobian(const Vec5& th) const {
  Mat25 J;
  for (int i = 0; i < 5; ++i) {
    J(0, i) = c_(i) * std::cos(th(i)) / m_total_;
    J(1, i) = -c_(i) * std::sin(th(i)) / m_total_;
  }
  return J;
}

Vec2 ChainModel::comJdotQdot(const Vec5& th, const Vec5& dth) const {
  Vec2 a = Vec2::Zero();
  for (int i = 0; i < 5; ++i) {
    const double w2 = dth(i) * dth(i);
    a(0) -= c_(i) * std::sin(th(i)) * w2;
    a(1) -= c_(i) * std::cos(th(i)) * w2;
  }
  return a / m_total_;
}

Mat5 ChainModel::massMatrix(const Vec5& th) const {
  Mat5 D;
  for (int i = 0; i < 5; ++i) {
    D(i, i) = p_(i, i);
    for (int j = i + 1; j < 5; ++j) {
      D(i, j) = p_(i, j) * std::cos(th(i) - th(j));
      D(j, i) = D(i, j);
    }
  }
  return D;
}

Mat5 ChainModel::coriolisMatrix(const Vec5& th, const Vec5& dth) const {
  Mat5 C;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) C(i, j) = p_(i, j) * std::sin(th(i) - th(j)) * dth(j);
  return C;
}

Vec5 ChainModel::coriolis(const Vec5& th, const Vec5& dth) const {
  Vec5 h;
  for (int i = 0; i < 5; ++i) {
    double s = 0.0;
    for (int j = 0; j < 5; ++j) s += p_(i, j) * std::sin(th(i) - th(j)) * dth(j) * dth(j);
    h(i) = s;
  }
  return h;
}

Vec5 ChainModel::gravityVector(const Vec5& th) const {
  Vec5 G;
  for (int i = 0; i < 5; ++i) G(i) = -g_(i) * std::sin(th(i));
  return G;
}

Vec5 ChainModel::forwardDynamics(const Vec5& th, const Vec5& dth, const Vec5& tau) const {
  const Mat5 D = massMatrix(th);
  return D.llt().solve(tau - coriolis(th, dth) - gravityVector(th));
}

double ChainModel::kineticEnergy(const Vec5& th, const Vec5& dth) const {
  return 0.5 * dth.dot(massMatrix(th) * dth);
}

double ChainModel::potentialEnergy(const Vec5& th) const {
  double v = 0.0;
  for (int i = 0; i < 5; ++i) v += g_(i) * std::cos(th(i));
  return v;
}

double ChainModel::zeta(const Vec5& th, const Vec5& dth) const {
  return (massMatrix(th) * dth).sum();
}

Mat5 jointTorqueMap() {
  Mat5 S = Mat5::Zero();
  S(0, 0) = -1.0;                  // stance ankle: ground/foot -> link 1
  S(0, 1) = 1.0;  S(1, 1) = -1.0;  // stance knee  q = θ1 − θ2
  S(1, 2) = 1.0;  S(2, 2) = -1.0;  // stance hip   q = θ2 − θ3
  S(3, 3) = 1.0;  S(2, 3) = -1.0;  // swing hip    q = θ4 − θ3 − π
  S(4, 4) = 1.0;  S(3, 4) = -1.0;  // swing knee   q = θ5 − θ4
  return S;
}

}  // namespace fivelink::model
