#pragma once
/// Convergence of a walk measured as a fixed point and a rate: the return
/// map of ζ0 (the angular momentum about the stance foot just after each
/// touchdown, or any other once-per-step cycle measure) fitted as the affine
/// map ζ(k+1) = a + b·ζ(k) by least squares over the settled tail of the run
/// (docs/metrics.md "Convergence"). Near a fixed point every smooth return
/// map is affine to first order, with slope the map's derivative there: for
/// a time-scale gait Δζ² (seed 002 eq. 18 on ζ0² = Δζ²η), for an HZD gait
/// δ²_zero (docs/hzd.md "The restricted Poincaré map"). So b is measured
/// beside that predicted rate, and the fixed point a/(1 − b) beside ζ0*.
///
/// steps_to_converge counts touchdowns against the MEASURED fixed point; it
/// is null, with a reason, when the run ends before the remaining drift
/// |ζ_n − ζ*| (the sum of the geometric series the fitted rate predicts) is
/// within the band. The one definition for summary.json, sweeps, maps, the
/// card and the gait front.
#include <optional>
#include <string>
#include <vector>

namespace fivelink::gait {

struct ReturnMapOptions {
  /// Relative band |ζ − ζ*| ≤ band·|ζ*| of steps_to_converge.
  double band = 0.02;
  /// Earliest index of the tail: zeta0[first] .. zeta0[n−1] are fitted as
  /// the pairs (ζ_k, ζ_{k+1}). Index 0 is the start (set by
  /// initial.zeta_scale, not by an impact); a stair moves it to the
  /// touchdown after which the map is the one to measure. The tail then
  /// starts at the latest index after it that a disturbance left off the
  /// map: the longest suffix (of at least min_pairs + 2 pairs) whose
  /// residual variance is within 9× of the best-fitting suffix's.
  int first = 1;
  /// Fewest pairs in the tail: 2 parameters and at least 2 residual degrees
  /// of freedom for the standard errors.
  int min_pairs = 4;
  /// A tail whose range is below this, relative to its mean, is constant:
  /// the slope is not identifiable (Sxx = 0 to rounding).
  double constant_rel = 1e-9;
  /// A tail whose range is below this, relative to its mean, is settled at
  /// the engine's resolution of ζ0: its touchdown-to-touchdown jitter on a
  /// settled walk is about 1e-5 relative (the HZD walk on the dehghani robot
  /// alternates within 4e-5 over its last 8 touchdowns), where a fit finds
  /// any slope, even a "growing 2-cycle". 1e-4 is about three times that
  /// jitter and 200 times below the 2 % band: "rate_not_measurable".
  double noise_floor_rel = 1e-4;
  /// The rate is reported only when its standard error is below this (a
  /// tail at the noise floor gives any slope): else "rate_not_measurable".
  double max_rate_se = 0.2;
};

/// What the fit found. `state` is one of:
///  - "converging": 0 ≤ b < 1, the fixed point attracts monotonically;
///  - "oscillating": −1 < b < 0, it attracts with alternating sign;
///  - "constant": the tail is constant (fixed point = its mean, no rate);
///  - "rate_not_measurable": the tail's spread is at the engine's
///    resolution (below noise_floor_rel) or at the noise level of the fit
///    (rate standard error above max_rate_se): fixed point = its mean;
///  - "oscillating_not_converging": b ≤ −1 (a 2-cycle or a growing one);
///  - "diverging": b ≥ 1 (no attracting fixed point);
///  - "too_few_touchdowns": fewer than min_pairs pairs in the tail.
struct ReturnMapFit {
  std::string state;
  int first = 0, pairs = 0;  ///< the settled tail: its first index and its number of pairs
  std::optional<double> a, rate, rate_se;         ///< ζ(k+1) = a + b ζ(k), b = rate
  std::optional<double> fixed_point, fixed_point_se;  ///< a/(1 − b) (or the tail's mean)
  std::optional<double> residual_rms;             ///< RMS of the fit's residuals
  /// |ζ_n − ζ*| / |ζ*|: the drift the fitted map still predicts after the
  /// last touchdown (its geometric series sums to it).
  std::optional<double> remaining_drift;
  /// With a rate in (−1, 1) and a drift above the band: the touchdowns more
  /// the fitted rate needs to bring it within the band.
  std::optional<int> steps_more;
  std::optional<int> steps_to_converge;  ///< stepsToConverge(zeta0, fixed_point, band)
  std::string reason;  ///< why steps_to_converge (or the rate) is null; empty otherwise
};

/// Fits the tail of `zeta0` (index 0 the start, k ≥ 1 just after touchdown k).
ReturnMapFit fitReturnMap(const std::vector<double>& zeta0, const ReturnMapOptions& options = {});

}  // namespace fivelink::gait
