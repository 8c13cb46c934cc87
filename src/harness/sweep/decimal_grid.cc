#include "harness/sweep/decimal_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace fivelink::harness {

int decimalsOf(double v) {
  if (!std::isfinite(v)) return -1;
  for (int d = 0; d <= 17; ++d)
    if (std::strtod(fmt::format("{:.{}f}", v, d).c_str(), nullptr) == v) return d;
  return -1;
}

namespace {

std::vector<double> linspace(double from, double to, int64_t count) {
  std::vector<double> v;
  for (int64_t j = 0; j < count; ++j)
    v.push_back(j == count - 1 ? to
                               : from + (to - from) * static_cast<double>(j) / static_cast<double>(count - 1));
  return v;
}

}  // namespace

std::vector<double> decimalGrid(double from, double to, int64_t count) {
  if (count <= 1) return {from};
  const int d_from = decimalsOf(from), d_to = decimalsOf(to);
  if (d_from < 0 || d_to < 0) return linspace(from, to, count);
  const int64_t n = count - 1;
  for (int e = std::max(d_from, d_to); e <= std::max(d_from, d_to) + 6; ++e) {
    const double scale = std::pow(10.0, e);
    // Scaled integers must stay exact in a double and far from int64 overflow.
    if (std::max(std::fabs(from), std::fabs(to)) * scale > 1e15) break;
    const auto f = static_cast<int64_t>(std::llround(from * scale));
    const auto t = static_cast<int64_t>(std::llround(to * scale));
    if ((t - f) % n != 0) continue;
    const int64_t step = (t - f) / n;
    std::vector<double> v;
    for (int64_t j = 0; j < count; ++j)
      v.push_back(std::strtod(fmt::format("{}e-{}", f + j * step, e).c_str(), nullptr));
    v.front() = from;  // already equal; kept exact by construction
    v.back() = to;
    return v;
  }
  return linspace(from, to, count);
}

}  // namespace fivelink::harness
