#include "controllers/dsp/dsp_load_sharing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

namespace fivelink::controllers {

void DspLoadSharing::validate() const {
  if (!std::isfinite(min_share) || min_share < 0.0 || min_share >= 0.5) {
    throw std::invalid_argument(fmt::format(
        "dsp_load_sharing: min_share = {} is outside [0, 0.5)", min_share));
  }
}

Vec5 shareLoad(const model::DspModel& est, const model::DspTerms& t, const Vec5& th,
               const Vec5& dth, const Vec5& T, const Vec3& ddp, const DspLoadSharing& opts,
               model::Vec2* lambda_d_out) {
  if (!opts.enabled) return T;
  const model::ChainModel& ch = est.chain();
  // θ̈ implied by the commanded p̈ (9) and the total ground force.
  Vec5 rhs;
  rhs << ddp - t.Rdot * dth, -t.Jdot * dth;
  const Vec5 ddth = t.RJ.partialPivLu().solve(rhs);
  const double mt = ch.totalMass();
  const model::Vec2 aG = ch.comJacobian(th) * ddth + ch.comJdotQdot(th, dth);
  const model::Vec2 F_tot = mt * aG + model::Vec2(0.0, mt * ch.params().gravity);
  const double beta =
      std::clamp(ch.com(th)(0) / est.L(), opts.min_share, 1.0 - opts.min_share);
  const model::Vec2 lambda_d = beta * F_tot;
  if (lambda_d_out) *lambda_d_out = lambda_d;
  // Null-space projector of Ĉ and the λ sensitivity of (12b).
  const model::Mat53 Cp = pseudoInverse(t.C);
  const Mat5 N = Mat5::Identity() - Cp * t.C;
  const model::Mat25 Sb2 = t.Sb.bottomRows<2>();
  const model::Mat25 A = -t.Sc2inv * Sb2 * N;
  const model::Vec2 lam = model::DspModel::lambda(t, T);
  model::Mat25 E = A;
  model::Vec2 r = lambda_d - lam;
  if (opts.zero_lead_ankle) {
    static const Mat5 kSinv = model::jointTorqueMap().inverse();
    const model::Vec2 perp(F_tot(1), -F_tot(0));  // perpᵀ λ = 0 ⇔ λ ∥ F_tot
    E.row(0) = kSinv.row(0) * N;
    E.row(1) = perp.transpose() * A;
    r(0) = -kSinv.row(0).dot(T);
    r(1) = -perp.dot(lam);
  }
  const model::Mat2 EEt = E * E.transpose();
  const Vec5 z = E.transpose() * EEt.inverse() * r;
  return T + N * z;
}

}  // namespace fivelink::controllers
