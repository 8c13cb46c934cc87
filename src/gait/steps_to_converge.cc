#include "gait/steps_to_converge.h"

#include <cmath>

namespace fivelink::gait {

int stepsToConverge(const std::vector<double>& z, double target, double tol) {
  if (z.empty() || target == 0.0) return -1;
  // Scan from the end: the answer is one past the last entry outside.
  for (size_t k = z.size(); k-- > 0;)
    if (!(std::abs(z[k] - target) <= tol * std::abs(target)))
      return k + 1 < z.size() ? static_cast<int>(k + 1) : -1;
  return 0;
}

int stepsToReconverge(const std::vector<double>& z, const std::vector<double>& u, double fixed, double tol) {
  if (z.empty() || fixed == 0.0) return -1;
  size_t kd = 1;
  while (kd < z.size() && kd < u.size() && std::abs(z[kd] - u[kd]) <= 1e-9 * std::abs(fixed)) ++kd;
  if (kd >= z.size()) kd = z.size();  // no difference: only the last value counts
  const std::vector<double> after(z.begin() + static_cast<long>(kd - 1), z.end());
  return stepsToConverge(after, fixed, tol);
}

std::vector<double> predictedZeta0(const PoincareMap& map, double zeta_scale, int touchdowns) {
  std::vector<double> z;
  const double eta_star = map.fixedPoint();
  if (!(std::isfinite(eta_star) && eta_star > 0.0)) return z;
  double zeta0 = zeta_scale * std::sqrt(map.delta_zeta_sq * eta_star);
  z.push_back(zeta0);
  for (int k = 0; k < touchdowns; ++k) {
    const double eta = zeta0 * zeta0 - map.phi2_1;  // ζ²(1) before impact k + 1 (eq. 15)
    if (!map.inDomain(eta)) break;
    zeta0 = std::sqrt(map.delta_zeta_sq * eta);
    z.push_back(zeta0);
  }
  return z;
}

PredictedSteps predictedSteps(const PoincareMap& map, double zeta_scale, double tol,
                              int max_touchdowns) {
  PredictedSteps p;
  const std::vector<double> z = predictedZeta0(map, zeta_scale, max_touchdowns);
  if (z.empty()) return p;
  const double star = std::sqrt(map.delta_zeta_sq * map.fixedPoint());
  if (static_cast<int>(z.size()) < max_touchdowns + 1) {
    p.left_domain = true;  // a pre-impact η outside D_p: no convergence claim
    return p;
  }
  p.steps = stepsToConverge(z, star, tol);
  return p;
}

}  // namespace fivelink::gait
