#pragma once
/// Order statistics of a sample, for sweep summaries.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

struct Percentiles {
  size_t count = 0;  ///< finite values used
  double min = 0, p5 = 0, p50 = 0, p95 = 0, max = 0, mean = 0;
  nlohmann::json toJson() const;  ///< {count, min, p5, p50, p95, max, mean}
};

/// Percentile p ∈ [0, 100] of an ascending-sorted, non-empty sample by linear
/// interpolation between closest ranks: x at rank r = p/100·(n − 1) (the
/// "type 7" definition, numpy's default).
double percentileSorted(const std::vector<double>& sorted, double p);
/// Statistics of the finite values of `values` (NaN/inf skipped); all zero
/// with count 0 when none is finite.
Percentiles describe(std::vector<double> values);

}  // namespace fivelink::harness
