#pragma once
/// An HZD gait: a phase variable, four outputs and their Bézier virtual
/// constraints (docs/hzd.md). In the project's absolute link angles q
/// (docs/conventions.md), chain order stance shank .. swing shank:
///   phase    θ(q) = c0 + c·q,  from θ⁺ (just after impact) to θ⁻ (just before),
///   s(q)   = (θ(q) − θ⁺)/(θ⁻ − θ⁺) ∈ [0, 1],
///   outputs  y = h0 + H0 q − h_d(s(q)),  H0 4×5, H = [H0; c] invertible,
///   h_d      Bézier of degree M (gait/hzd/bezier.h).
/// On the zero-dynamics manifold (y = 0) the configuration is a function of θ:
///   q(θ) = H⁻¹ [h_d(s(θ)) − h0; θ − c0],  λ(θ) = dq/dθ = H⁻¹ [h_d'(s)/(θ⁻ − θ⁺); 1].
#include "gait/hzd/bezier.h"
#include "gait/timescale/trajectory.h"
#include "model/types.h"

namespace fivelink::gait {

using Mat45 = Eigen::Matrix<double, 4, 5>;

class HzdGait {
 public:
  HzdGait() = default;
  /// Throws std::invalid_argument (one line: the quantity and its allowed
  /// range) when θ⁺ = θ⁻, M < 3, a value is not finite, or [H0; c] is singular.
  HzdGait(double c0, const Vec5& c, double theta_plus, double theta_minus, const Vec4& h0,
          const Mat45& H0, const BezierCoeffs& alpha);

  double c0() const { return c0_; }
  const Vec5& c() const { return c_; }
  double thetaPlus() const { return theta_plus_; }
  double thetaMinus() const { return theta_minus_; }
  double thetaSpan() const { return theta_minus_ - theta_plus_; }
  const Vec4& h0() const { return h0_; }
  const Mat45& H0() const { return H0_; }
  const BezierCoeffs& alpha() const { return alpha_; }
  int degree() const { return static_cast<int>(alpha_.cols()) - 1; }
  /// H⁻¹ of H = [H0; c].
  const model::Mat5& Hinv() const { return Hinv_; }

  double phase(const Vec5& q) const { return c0_ + c_.dot(q); }
  double phaseOf(double theta) const { return (theta - theta_plus_) / thetaSpan(); }
  /// h_d at s (derivatives with respect to s). No allocation.
  BezierPoint desired(double s) const { return evalBezier(alpha_, s); }
  /// y(q) = h0 + H0 q − h_d(s(q)) (rad).
  Vec4 output(const Vec5& q) const;
  /// ẏ = (H0 − h_d'(s)/(θ⁻ − θ⁺) c) q̇ (rad/s).
  Vec4 outputRate(const Vec5& q, const Vec5& dq) const;
  /// The manifold y = 0 at phase θ: q(θ), λ = dq/dθ, λ' = d²q/dθ²
  /// (TrajectoryPoint fields q, dq, ddq; derivatives with respect to θ).
  TrajectoryPoint manifold(double theta) const;

  /// Replaces the Bézier coefficients (same degree) and θ⁺.
  void setAlpha(const BezierCoeffs& alpha) { alpha_ = alpha; }
  void setThetaPlus(double theta_plus) { theta_plus_ = theta_plus; }

 private:
  double c0_ = 0.0;
  Vec5 c_ = Vec5::Zero();
  double theta_plus_ = 0.0, theta_minus_ = 1.0;
  Vec4 h0_ = Vec4::Zero();
  Mat45 H0_ = Mat45::Zero();
  BezierCoeffs alpha_ = BezierCoeffs::Zero(4, 4);
  model::Mat5 Hinv_ = model::Mat5::Identity();
};

/// The default coordinates of an HZD gait (docs/hzd.md "Coordinates"):
/// the outputs are the four actuated joint angles of model::jointTorqueMap()
/// (stance knee θ1 − θ2, stance hip θ2 − θ3, swing hip θ4 − θ3 − π, swing knee
/// θ5 − θ4), and the phase is the mean absolute angle of the stance shank and
/// thigh, θ = (θ1 + θ2)/2.
struct HzdCoordinates {
  double c0 = 0.0;
  Vec5 c = Vec5::Zero();
  Vec4 h0 = Vec4::Zero();
  Mat45 H0 = Mat45::Zero();
};
HzdCoordinates jointAngleCoordinates();

}  // namespace fivelink::gait
