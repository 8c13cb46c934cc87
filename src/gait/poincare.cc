#include "gait/poincare.h"

#include <algorithm>
#include <cmath>

namespace fivelink::gait {

double PoincareMap::fixedPoint() const {
  if (delta_zeta_sq == 1.0) return std::numeric_limits<double>::quiet_NaN();
  return phi2_1 / (delta_zeta_sq - 1.0);
}

double PoincareMap::domainLo() const {
  const double zeta_lo = delta_zeta_sq > 0.0 ? phi2_max / delta_zeta_sq
                                             : std::numeric_limits<double>::infinity();
  return std::max(zeta_lo, friction_eta_lo);
}

bool PoincareMap::inDomain(double eta) const {
  return std::isfinite(eta) && zetaSqMargin(eta) > 0.0 && eta > friction_eta_lo &&
         eta < friction_eta_hi;
}

Convergence iterateMap(const PoincareMap& map, double eta0, double rel_tol, int max_steps) {
  Convergence c;
  const double eta_star = map.fixedPoint();
  const bool have_star = std::isfinite(eta_star) && eta_star > 0.0;
  double eta = eta0;
  for (int k = 0; k <= max_steps; ++k) {
    c.eta.push_back(eta);
    if (!map.inDomain(eta)) {
      c.left_domain = true;
      return c;
    }
    if (have_star && std::abs(std::sqrt(eta) - std::sqrt(eta_star)) <=
                         rel_tol * std::sqrt(eta_star)) {
      c.converged = true;
      c.steps = k;
      return c;
    }
    if (k == max_steps) break;
    c.zeta0.push_back(std::sqrt(map.delta_zeta_sq * eta));
    eta = map.apply(eta);
  }
  return c;
}

}  // namespace fivelink::gait
