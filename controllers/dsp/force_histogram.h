#pragma once
/// Quantiles of a per-step error stream without storing the samples (no
/// allocation on the control path): used for the engine-vs-(12b) force
/// comparison of the DSP runs.
#include <algorithm>
#include <array>
#include <cmath>

namespace fivelink::controllers {

/// Fixed-bin histogram of force differences (0.25 N bins up to 500 N, the
/// last bin open): quantiles without storing samples (no allocation per step).
struct ForceHistogram {
  static constexpr int kBins = 2000;
  static constexpr double kBinN = 0.25;
  std::array<long, kBins> bins{};
  long count = 0;
  void add(double f) {
    const int b = std::isfinite(f) ? std::clamp(static_cast<int>(f / kBinN), 0, kBins - 1) : kBins - 1;
    ++bins[b];
    ++count;
  }
  /// Upper edge of the bin holding quantile q in [0, 1] (N); 0 when empty.
  double quantile(double q) const {
    if (count == 0) return 0.0;
    const long rank = static_cast<long>(std::ceil(q * static_cast<double>(count)));
    long seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += bins[b];
      if (seen >= std::max<long>(rank, 1)) return (b + 1) * kBinN;
    }
    return kBins * kBinN;
  }
  /// Samples at or above f (to the bin resolution).
  long over(double f) const {
    long n = 0;
    for (int b = static_cast<int>(f / kBinN); b < kBins; ++b) n += bins[b];
    return n;
  }
};

}  // namespace fivelink::controllers
