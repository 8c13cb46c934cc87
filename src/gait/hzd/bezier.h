#pragma once
/// Bézier polynomials of degree M with vector coefficients, the desired
/// outputs h_d(s) of an HZD gait (docs/hzd.md "Bézier outputs"):
///   h_d(s) = Σ_{k=0..M} α_k · M!/(k!(M−k)!) · s^k (1 − s)^(M−k),   s ∈ [0, 1]
/// (outside [0, 1] the polynomial is extrapolated). Then
///   h_d(0) = α_0, h_d(1) = α_M, h_d'(0) = M(α_1 − α_0), h_d'(1) = M(α_M − α_{M−1}),
///   h_d'(s)  = M Σ_{k<M} (α_{k+1} − α_k) B_{k,M−1}(s),
///   h_d''(s) = M(M−1) Σ_{k<M−1} (α_{k+2} − 2α_{k+1} + α_k) B_{k,M−2}(s).
#include <Eigen/Core>

namespace fivelink::gait {

using Vec4 = Eigen::Vector4d;
/// Coefficients α: row i = output i, column k = α_k (4 × (M+1)).
using BezierCoeffs = Eigen::Matrix<double, 4, Eigen::Dynamic>;

/// h_d, h_d', h_d'' at one s (derivatives with respect to s).
struct BezierPoint {
  Vec4 h = Vec4::Zero(), dh = Vec4::Zero(), ddh = Vec4::Zero();
};

/// Bernstein basis B_{k,n}(s) = n!/(k!(n−k)!) s^k (1−s)^(n−k).
double bernstein(int n, int k, double s);

/// h_d and its first two derivatives at s. M = alpha.cols() − 1 ≥ 2. No allocation.
BezierPoint evalBezier(const BezierCoeffs& alpha, double s);

}  // namespace fivelink::gait
