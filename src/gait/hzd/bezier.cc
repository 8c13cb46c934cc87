#include "gait/hzd/bezier.h"

#include <cmath>

namespace fivelink::gait {

double bernstein(int n, int k, double s) {
  if (k < 0 || k > n) return 0.0;
  double binom = 1.0;
  for (int j = 1; j <= k; ++j) binom = binom * (n - k + j) / j;
  return binom * std::pow(s, k) * std::pow(1.0 - s, n - k);
}

BezierPoint evalBezier(const BezierCoeffs& a, double s) {
  const int m = static_cast<int>(a.cols()) - 1;
  BezierPoint p;
  for (int k = 0; k <= m; ++k) p.h += a.col(k) * bernstein(m, k, s);
  for (int k = 0; k < m; ++k) p.dh += (a.col(k + 1) - a.col(k)) * (m * bernstein(m - 1, k, s));
  for (int k = 0; k + 1 < m; ++k)
    p.ddh += (a.col(k + 2) - 2.0 * a.col(k + 1) + a.col(k)) * (m * (m - 1) * bernstein(m - 2, k, s));
  return p;
}

}  // namespace fivelink::gait
