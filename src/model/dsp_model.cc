#include "model/dsp_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>

namespace fivelink::model {
namespace {

using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec7l = Eigen::Matrix<double, 7, 1>;

Vec2 dir(double angle) { return Vec2(std::sin(angle), std::cos(angle)); }

double wrapTwoPi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

// Interior angle at the proximal end of a two-link leg (a, then b) whose ends
// are `r` apart (law of cosines). Throws when the leg cannot span r.
double proximalAngle(double a, double b, double r, const char* leg) {
  if (!(r < a + b) || !(r > std::abs(a - b))) {
    throw std::runtime_error(fmt::format(
        "dsp_model: inverse kinematics: {} leg cannot reach, hip-foot distance {:.4f} m "
        "outside ({:.4f}, {:.4f}) m",
        leg, r, std::abs(a - b), a + b));
  }
  return std::acos((a * a + r * r - b * b) / (2.0 * a * r));
}

}  // namespace

DspModel::DspModel(const ChainModel& chain, double L) : chain_(chain), L_(L) {
  const double reach = leadLegLength() + rearLegLength();
  if (!std::isfinite(L) || std::abs(L) < 0.05 || std::abs(L) >= reach) {
    throw std::invalid_argument(fmt::format(
        "dsp_model: foot offset L = {} m is outside 0.05 <= |L| < {:.3f} m", L, reach));
  }
}

double DspModel::leadLegLength() const { return chain_.params().l[0] + chain_.params().l[1]; }
double DspModel::rearLegLength() const { return chain_.params().l[3] + chain_.params().l[4]; }

Vec3 DspModel::p(const Vec5& th) const {
  const Vec2 h = chain_.hip(th);
  return Vec3(h(0), h(1), th(2));
}

Mat35 DspModel::R(const Vec5& th) const {
  const auto& l = chain_.params().l;
  Mat35 R = Mat35::Zero();
  for (int i : {0, 1}) {
    R(0, i) = l[i] * std::cos(th(i));
    R(1, i) = -l[i] * std::sin(th(i));
  }
  R(2, 2) = 1.0;
  return R;
}

Vec3 DspModel::RdotQdot(const Vec5& th, const Vec5& dth) const {
  const auto& l = chain_.params().l;
  Vec3 a = Vec3::Zero();
  for (int i : {0, 1}) {
    const double w2 = dth(i) * dth(i);
    a(0) -= l[i] * std::sin(th(i)) * w2;
    a(1) -= l[i] * std::cos(th(i)) * w2;
  }
  return a;
}

Vec2 DspModel::phi(const Vec5& th) const {
  const Vec2 e = chain_.swingFoot(th);
  return Vec2(e(0) - L_, e(1));
}

Mat25 DspModel::J(const Vec5& th) const { return chain_.swingFootJacobian(th); }

Vec2 DspModel::JdotQdot(const Vec5& th, const Vec5& dth) const {
  return chain_.swingFootJdotQdot(th, dth);
}

Mat5 DspModel::RJ(const Vec5& th) const {
  Mat5 M;
  M.topRows<3>() = R(th);
  M.bottomRows<2>() = J(th);
  return M;
}

double DspModel::conditionNumber(const Vec5& th) const {
  const Eigen::JacobiSVD<Mat5> svd(RJ(th));
  const Vec5 sv = svd.singularValues();
  return sv(0) / sv(4);
}

Vec5 DspModel::dthetaFromDp(const Vec5& th, const Vec3& dp) const {
  Vec5 rhs;
  rhs << dp, 0.0, 0.0;
  return RJ(th).partialPivLu().solve(rhs);
}

Vec5 DspModel::ddthetaFromDdp(const Vec5& th, const Vec5& dth, const Vec3& ddp) const {
  Vec5 rhs;
  rhs << ddp - RdotQdot(th, dth), -JdotQdot(th, dth);
  return RJ(th).partialPivLu().solve(rhs);
}

Vec2 DspModel::hipToFootDistances(const Vec2& hip) const {
  return Vec2(hip.norm(), (Vec2(L_, 0.0) - hip).norm());
}

Vec5 DspModel::inverseKinematics(const Vec3& pp) const {
  const auto& l = chain_.params().l;
  const Vec2 hip(pp(0), pp(1));
  Vec5 th;
  // Leading leg, walked up from the base foot: shank (l1) then thigh (l2).
  // The knee sits ahead (+x) of the foot→hip line: θ1 = φ + γ1.
  const double r1 = hip.norm();
  const double phi1 = std::atan2(hip(0), hip(1));
  th(0) = phi1 + proximalAngle(l[0], l[1], r1, "leading");
  const Vec2 knee1 = l[0] * dir(th(0));
  th(1) = std::atan2(hip(0) - knee1(0), hip(1) - knee1(1));
  th(2) = pp(2);
  // Rear leg, walked down from the hip: thigh (l4) then shank (l5). Knee
  // ahead of the hip→foot line: θ4 = ψ − γ4 (θ ≈ π, smaller θ is more +x).
  const Vec2 foot(L_, 0.0);
  const Vec2 f = foot - hip;
  const double psi = wrapTwoPi(std::atan2(f(0), f(1)));
  th(3) = psi - proximalAngle(l[3], l[4], f.norm(), "rear");
  const Vec2 knee2 = hip + l[3] * dir(th(3));
  th(4) = wrapTwoPi(std::atan2(foot(0) - knee2(0), foot(1) - knee2(1)));
  return th;
}

Vec5 DspModel::inverseKinematicsClamped(const Vec3& pp, double f) const {
  if (!(f > 0.5 && f < 1.0)) {
    throw std::invalid_argument(
        fmt::format("dsp_model: max_reach_fraction = {} is outside (0.5, 1)", f));
  }
  Vec3 q = pp;
  const double dx[2] = {pp(0), pp(0) - L_};
  const double reach[2] = {f * leadLegLength(), f * rearLegLength()};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dx[k]) >= reach[k]) {
      throw std::runtime_error(fmt::format(
          "dsp_model: clamped inverse kinematics: hip x offset {:.4f} m exceeds {:.4f} m of the {} "
          "leg",
          dx[k], reach[k], k == 0 ? "leading" : "rear"));
    }
    q(1) = std::min(q(1), std::sqrt(reach[k] * reach[k] - dx[k] * dx[k]));
  }
  return inverseKinematics(q);
}

DspTerms DspModel::terms(const Vec5& th, const Vec5& dth) const {
  const auto& l = chain_.params().l;
  DspTerms t;
  t.p = p(th);
  t.R = R(th);
  t.J = J(th);
  t.dp = t.R * dth;
  t.phi = phi(th);
  t.dphi = t.J * dth;
  for (int i : {0, 1}) {
    t.Rdot(0, i) = -l[i] * std::sin(th(i)) * dth(i);
    t.Rdot(1, i) = -l[i] * std::cos(th(i)) * dth(i);
  }
  for (int i : {0, 1, 3, 4}) {
    t.Jdot(0, i) = -l[i] * std::sin(th(i)) * dth(i);
    t.Jdot(1, i) = -l[i] * std::cos(th(i)) * dth(i);
  }
  t.RJ.topRows<3>() = t.R;
  t.RJ.bottomRows<2>() = t.J;
  t.D = chain_.massMatrix(th);
  t.H = chain_.coriolis(th, dth) + chain_.gravityVector(th);

  Mat5 RJdot;
  RJdot.topRows<3>() = t.Rdot;
  RJdot.bottomRows<2>() = t.Jdot;
  // S_a = [Ṙ; J̇][R; J]⁻¹  ⇔  [R; J]ᵀ S_aᵀ = [Ṙ; J̇]ᵀ.
  t.Sa = t.RJ.transpose().partialPivLu().solve(RJdot.transpose()).transpose();
  // S_b = [R; J] D⁻¹ = ((D⁻¹)[R; J]ᵀ)ᵀ with D symmetric positive definite.
  const Eigen::LLT<Mat5> llt(t.D);
  t.Sb = llt.solve(t.RJ.transpose()).transpose();
  t.Sc = t.Sb * t.J.transpose();

  const Mat3 Sa11 = t.Sa.topLeftCorner<3, 3>();
  const Mat23 Sa21 = t.Sa.bottomLeftCorner<2, 3>();
  const Mat35 Sb1 = t.Sb.topRows<3>();
  const Mat25 Sb2 = t.Sb.bottomRows<2>();
  const Mat32 Sc1 = t.Sc.topRows<3>();
  const Mat2 Sc2 = t.Sc.bottomRows<2>();
  t.Sc2inv = Sc2.inverse();
  t.B = Sa11 - Sc1 * t.Sc2inv * Sa21;
  t.C = Sb1 - Sc1 * t.Sc2inv * Sb2;
  return t;
}

Vec3 DspModel::ddp(const DspTerms& t, const Vec5& T) {
  return t.B * t.dp + t.C * (T - t.H);
}

Vec2 DspModel::lambda(const DspTerms& t, const Vec5& T) {
  const Mat23 Sa21 = t.Sa.bottomLeftCorner<2, 3>();
  const Mat25 Sb2 = t.Sb.bottomRows<2>();
  return -t.Sc2inv * (Sa21 * t.dp + Sb2 * (T - t.H));
}

DspKktSolution DspModel::solveKkt(const Vec5& th, const Vec5& dth, const Vec5& T,
                                  double w) const {
  const Mat25 Jm = J(th);
  Mat7 K = Mat7::Zero();
  K.topLeftCorner<5, 5>() = chain_.massMatrix(th);
  K.topRightCorner<5, 2>() = -Jm.transpose();
  K.bottomLeftCorner<2, 5>() = Jm;
  Vec7l rhs;
  rhs.head<5>() = T - chain_.coriolis(th, dth) - chain_.gravityVector(th);
  rhs.tail<2>() = -JdotQdot(th, dth) - 2.0 * w * (Jm * dth) - w * w * phi(th);
  const Vec7l x = K.partialPivLu().solve(rhs);
  DspKktSolution s;
  s.ddtheta = x.head<5>();
  s.lambda = x.tail<2>();
  return s;
}

DspFootForces DspModel::footForces(const Vec5& th, const Vec5& dth, const Vec5& T) const {
  const DspKktSolution s = solveKkt(th, dth, T);
  const double mt = chain_.totalMass();
  const Vec2 aG = chain_.comJacobian(th) * s.ddtheta + chain_.comJdotQdot(th, dth);
  DspFootForces f;
  f.rear = s.lambda;
  f.lead = mt * aG + Vec2(0.0, mt * chain_.params().gravity) - s.lambda;
  return f;
}

}  // namespace fivelink::model
