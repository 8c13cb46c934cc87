#pragma once
/// One-dimensional Poincaré map of the unactuated dynamics (seed 002 §3.1).
/// η = ζ²(s = 1), the squared angular momentum about the stance foot just
/// before impact ((kg·m²/s)²); ζ0² = Δζ² η is its value just after.
#include <limits>
#include <vector>

namespace fivelink::gait {

struct PoincareMap {
  double delta_zeta_sq = 0.0;  ///< Δζ² (eq. 12), dimensionless
  double phi2_1 = 0.0;         ///< φ2(1) (eq. 15), (kg·m²/s)²
  double phi2_max = 0.0;       ///< max_{0≤s≤1} φ2(s), (kg·m²/s)²
  /// η-interval where the friction and lift-off conditions of eq. (31) hold
  /// (they are affine in η at every s); ±inf when unbounded, lo > hi if empty.
  double friction_eta_lo = -std::numeric_limits<double>::infinity();
  double friction_eta_hi = std::numeric_limits<double>::infinity();

  /// p(η) = Δζ² η − φ2(1), eq. (18).
  double apply(double eta) const { return delta_zeta_sq * eta - phi2_1; }
  /// η* = φ2(1) / (Δζ² − 1), eq. (21); NaN when Δζ² = 1.
  double fixedPoint() const;
  /// Δζ² < 1 (eq. 22, first part).
  bool stable() const { return delta_zeta_sq < 1.0; }
  /// ζ² margin of eq. (19): Δζ² η − max φ2 (must be > 0).
  double zetaSqMargin(double eta) const { return delta_zeta_sq * eta - phi2_max; }
  /// η ∈ D_p, eq. (31): ζ² margin > 0 and inside the friction interval.
  bool inDomain(double eta) const;
  /// Lower/upper end of D_p in η (eq. 31).
  double domainLo() const;
  double domainHi() const { return friction_eta_hi; }
};

/// Iterates η_{k+1} = p(η_k) from η_0 (pre-impact value before the first
/// impact). steps = the first k with |√η_k − √η*| ≤ rel_tol·√η* (the same
/// relative error as in ζ0, since ζ0 = Δζ√η). Stops early if η_k leaves D_p.
struct Convergence {
  bool converged = false;
  bool left_domain = false;
  int steps = -1;                ///< -1 when not converged within max_steps
  std::vector<double> eta;       ///< η_0 .. η_last
  std::vector<double> zeta0;     ///< ζ0 after each impact, our sign (> 0)
};
Convergence iterateMap(const PoincareMap& map, double eta0, double rel_tol = 1e-2,
                       int max_steps = 200);

}  // namespace fivelink::gait
