#include "gait/return_map_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gait/steps_to_converge.h"

namespace fivelink::gait {
namespace {

/// Ordinary least squares of y = a + b x: the slope's and the fixed point's
/// standard errors from the residual variance s² = SSR / (n − 2).
struct Regression {
  double a = 0.0, b = 0.0, s2 = 0.0, sxx = 0.0, xbar = 0.0;
  int n = 0;
};

Regression regress(const std::vector<double>& z, int first) {
  Regression r;
  r.n = static_cast<int>(z.size()) - 1 - first;
  double xs = 0.0, ys = 0.0;
  for (int k = first; k + 1 < static_cast<int>(z.size()); ++k) {
    xs += z[k];
    ys += z[k + 1];
  }
  r.xbar = xs / r.n;
  const double ybar = ys / r.n;
  double sxy = 0.0;
  for (int k = first; k + 1 < static_cast<int>(z.size()); ++k) {
    r.sxx += (z[k] - r.xbar) * (z[k] - r.xbar);
    sxy += (z[k] - r.xbar) * (z[k + 1] - ybar);
  }
  r.b = r.sxx > 0.0 ? sxy / r.sxx : 0.0;
  r.a = ybar - r.b * r.xbar;
  double ssr = 0.0;
  for (int k = first; k + 1 < static_cast<int>(z.size()); ++k) {
    const double e = z[k + 1] - (r.a + r.b * z[k]);
    ssr += e * e;
  }
  r.s2 = r.n > 2 ? ssr / (r.n - 2) : 0.0;
  return r;
}

/// The tail's mean and its standard error: the fixed point when no rate is measurable.
void meanFixedPoint(const std::vector<double>& z, int first, ReturnMapFit& f) {
  double sum = 0.0, sq = 0.0;
  const int n = static_cast<int>(z.size()) - first;
  for (int k = first; k < static_cast<int>(z.size()); ++k) sum += z[k];
  const double mean = sum / n;
  for (int k = first; k < static_cast<int>(z.size()); ++k) sq += (z[k] - mean) * (z[k] - mean);
  f.fixed_point = mean;
  f.fixed_point_se = n > 1 ? std::sqrt(sq / (n - 1) / n) : 0.0;
}

/// steps_to_converge against the fixed point, or null with the reason.
void countSteps(const std::vector<double>& z, const ReturnMapOptions& o, ReturnMapFit& f) {
  const double star = *f.fixed_point;
  f.remaining_drift = std::abs(z.back() - star) / std::abs(star);
  if (*f.remaining_drift > o.band) {
    if (f.rate && std::abs(*f.rate) < 1.0 && *f.rate != 0.0)
      f.steps_more = static_cast<int>(std::ceil(std::log(o.band / *f.remaining_drift) / std::log(std::abs(*f.rate))));
    f.reason = fmt::format("the run ended {:.2f} % from the fitted fixed point, outside the {:.3g} % band{}",
                           100.0 * *f.remaining_drift, 100.0 * o.band,
                           f.steps_more ? fmt::format(" (the fitted rate needs about {} more touchdowns)", *f.steps_more)
                                        : std::string());
    return;
  }
  const int k = stepsToConverge(z, star, o.band);
  if (k >= 0) f.steps_to_converge = k;
  else f.reason = "zeta0 is not inside the band at the last touchdown";
}

/// The settled tail: the longest suffix from `first` (at least min_pairs + 2
/// pairs) whose residual variance is within 9× (RMS within 3×) of the
/// best-fitting such suffix's. A push, a riser or the onset of a slope puts
/// pairs off the map; a suffix holding them fits far worse, and is left out.
int settledFirst(const std::vector<double>& z, int first, const ReturnMapOptions& o) {
  const int last = static_cast<int>(z.size()) - 1 - (o.min_pairs + 2);  // the shortest candidate's start
  if (last <= first) return first;
  std::vector<double> s2(static_cast<size_t>(last - first + 1));
  double best = std::numeric_limits<double>::infinity();
  for (int k = first; k <= last; ++k) best = std::min(best, s2[k - first] = regress(z, k).s2);
  const double floor = 1e-12 * std::abs(z.back());  // rounding: an exact sequence keeps its whole tail
  const double limit = std::max(9.0 * best, floor * floor);
  for (int k = first; k <= last; ++k)
    if (s2[k - first] <= limit) return k;
  return first;
}

}  // namespace

ReturnMapFit fitReturnMap(const std::vector<double>& z, const ReturnMapOptions& o) {
  ReturnMapFit f;
  f.first = std::max(0, o.first);
  f.pairs = std::max(0, static_cast<int>(z.size()) - 1 - f.first);
  if (f.pairs < o.min_pairs) {
    f.state = "too_few_touchdowns";
    f.reason = fmt::format("{} touchdown pairs after index {}, the fit needs {}", f.pairs, f.first, o.min_pairs);
    return f;
  }
  f.first = settledFirst(z, f.first, o);
  f.pairs = static_cast<int>(z.size()) - 1 - f.first;
  const auto [lo, hi] = std::minmax_element(z.begin() + f.first, z.end());
  const Regression r = regress(z, f.first);
  const double scale = std::max(std::abs(r.xbar), 1e-300);
  if (*hi - *lo <= o.constant_rel * scale) {
    f.state = "constant";
    meanFixedPoint(z, f.first, f);
    f.reason = "the tail is constant: the rate is not identifiable";
    countSteps(z, o, f);
    return f;
  }
  const double rate_se = std::sqrt(r.s2 / r.sxx);
  f.residual_rms = std::sqrt(r.s2 * (r.n - 2) / r.n);
  if (*hi - *lo <= o.noise_floor_rel * scale) {
    f.state = "rate_not_measurable";
    meanFixedPoint(z, f.first, f);
    f.reason = fmt::format("the tail's spread ({:.2g} relative) is at the engine's resolution of zeta0 (below {:.2g})",
                           (*hi - *lo) / scale, o.noise_floor_rel);
    countSteps(z, o, f);
    return f;
  }
  if (rate_se > o.max_rate_se) {
    f.state = "rate_not_measurable";
    meanFixedPoint(z, f.first, f);
    f.reason = fmt::format("the tail's spread is at the fit's noise level (rate standard error {:.2g})", rate_se);
    countSteps(z, o, f);
    return f;
  }
  f.a = r.a;
  f.rate = r.b;
  f.rate_se = rate_se;
  // |b| = 1 to rounding (a 2-cycle, a constant drift) attracts nothing either.
  if (std::abs(r.b) >= 1.0 - 1e-9) {
    f.state = r.b > 0.0 ? "diverging" : "oscillating_not_converging";
    f.reason = fmt::format("fitted rate {:.3f}: no attracting fixed point", r.b);
    return f;
  }
  f.state = r.b >= 0.0 ? "converging" : "oscillating";
  const double star = r.a / (1.0 - r.b);
  f.fixed_point = star;
  // Delta method on a/(1 − b): Var = s²[1/n + (x̄ − ζ*)²/Sxx] / (1 − b)².
  f.fixed_point_se = std::sqrt(r.s2 * (1.0 / r.n + (r.xbar - star) * (r.xbar - star) / r.sxx)) / (1.0 - r.b);
  countSteps(z, o, f);
  return f;
}

}  // namespace fivelink::gait
