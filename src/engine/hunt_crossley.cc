#include "engine/hunt_crossley.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::engine {
namespace {

void require(bool ok, const char* key, double v, const char* range) {
  if (!ok) {
    throw std::invalid_argument(
        fmt::format("hunt_crossley: {} = {} outside {}", key, v, range));
  }
}

/// φ(h) = (1 − e^{−h}) / h for h >= 0, φ(0) = 1 (expm1 keeps it accurate at small h).
double phi(double h) { return h < 1e-12 ? 1.0 - 0.5 * h : -std::expm1(-h) / h; }

}  // namespace

void HuntCrossleyParams::validate() const {
  auto fin = [](double v) { return std::isfinite(v); };
  require(fin(k_v) && k_v > 0.0, "k_v", k_v, "(0, inf) N/m^n");
  require(fin(delta_v) && delta_v >= 0.0, "delta_v", delta_v, "[0, inf) N*s/m^(n+1)");
  require(fin(n) && n >= 1.0 && n <= 3.0, "n", n, "[1, 3]");
  require(fin(alpha1) && alpha1 > 0.0, "alpha1", alpha1, "(0, inf) 1/m");
  require(fin(alpha2) && alpha2 >= 0.0, "alpha2", alpha2, "[0, inf) s/m");
  require(fin(alpha3) && alpha3 >= 0.0, "alpha3", alpha3, "[0, inf) s/m");
  require(fin(beta) && beta > 0.0 && beta <= 5.0, "beta", beta, "(0, 5]");
}

double huntCrossleyNormal(const HuntCrossleyParams& p, double gap, double gap_rate) {
  if (gap >= 0.0) return 0.0;
  const double yn = std::pow(-gap, p.n);  // |y|^n
  const double f = p.k_v * yn - p.delta_v * yn * gap_rate;
  return f > 0.0 ? f : 0.0;
}

double lugreAdvance(const HuntCrossleyParams& p, double rho, double xd, double dt,
                    double* rho_mean) {
  const double c = p.alpha1 / p.beta * std::abs(xd);  // 1/s
  const double h = c * dt;
  const double ph = phi(h);
  const double rho_next = rho * std::exp(-h) + xd * dt * ph;
  if (rho_mean) {
    if (h < 1e-12) {
      *rho_mean = rho + 0.5 * xd * dt;
    } else {
      const double rho_ss = xd / c;  // (β/α1) sign(ẋ)
      *rho_mean = rho_ss + (rho - rho_ss) * ph;
    }
  }
  return rho_next;
}

HuntCrossleyForce huntCrossleyLuGre(const HuntCrossleyParams& p, double gap, double gap_rate,
                                    double xd, double dt, LuGreState* state) {
  if (!(std::isfinite(gap) && std::isfinite(gap_rate) && std::isfinite(xd))) {
    throw std::invalid_argument(fmt::format(
        "hunt_crossley: non-finite contact kinematics (gap {}, gap rate {}, slip {})", gap,
        gap_rate, xd));
  }
  if (!(dt > 0.0 && std::isfinite(dt))) {
    throw std::invalid_argument(fmt::format("hunt_crossley: dt = {} outside (0, inf) s", dt));
  }
  HuntCrossleyForce out;
  if (gap >= 0.0) {
    state->rho = 0.0;
    return out;
  }
  out.normal = huntCrossleyNormal(p, gap, gap_rate);
  const double rho0 = state->rho;
  const double rho1 = lugreAdvance(p, rho0, xd, dt, &out.rho_mean);
  out.rho_dot = (rho1 - rho0) / dt;
  const double f_t = (p.alpha1 * out.rho_mean + p.alpha2 * out.rho_dot + p.alpha3 * xd) * out.normal;
  out.tangential = -f_t;
  state->rho = rho1;
  return out;
}

double huntCrossleyStaticPenetration(const HuntCrossleyParams& p, double load) {
  if (!(std::isfinite(load) && load >= 0.0)) {
    throw std::invalid_argument(fmt::format("hunt_crossley: load = {} outside [0, inf) N", load));
  }
  return std::pow(load / p.k_v, 1.0 / p.n);
}

}  // namespace fivelink::engine
