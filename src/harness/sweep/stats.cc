// Order statistics for sweep summaries (linear-interpolation percentiles).
#include "harness/sweep/stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fivelink::harness {

double percentileSorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("percentileSorted: empty sample");
  if (!(p >= 0.0 && p <= 100.0))
    throw std::invalid_argument("percentileSorted: p must be in [0, 100]");
  const double r = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(r));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = r - static_cast<double>(lo);
  return f == 0.0 ? sorted[lo] : sorted[lo] + f * (sorted[hi] - sorted[lo]);
}

Percentiles describe(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(),
                              [](double v) { return !std::isfinite(v); }),
               values.end());
  Percentiles out;
  out.count = values.size();
  if (values.empty()) return out;
  std::sort(values.begin(), values.end());
  out.min = values.front();
  out.max = values.back();
  out.p5 = percentileSorted(values, 5.0);
  out.p50 = percentileSorted(values, 50.0);
  out.p95 = percentileSorted(values, 95.0);
  double sum = 0.0;  // sorted order: the same sum whatever the run order
  for (double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  return out;
}

nlohmann::json Percentiles::toJson() const {
  return {{"count", count}, {"min", min}, {"p5", p5}, {"p50", p50},
          {"p95", p95},     {"max", max}, {"mean", mean}};
}

}  // namespace fivelink::harness
