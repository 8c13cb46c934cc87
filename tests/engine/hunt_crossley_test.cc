// The pure Hunt-Crossley / LuGre law (seed 002 eqs. 41-42, Table 3) against
// its formulas: normal force, no adhesion, static penetration, steady sliding
// F_t -> beta F_n, friction sign, stiction spring, exact bristle update and
// its stability at dt = 0.5 ms for fast slip.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/hunt_crossley.h"

namespace fivelink::testing {
namespace {

using engine::HuntCrossleyForce;
using engine::HuntCrossleyParams;
using engine::LuGreState;

constexpr double kPlantDt = 0.0005;  // the plants' timestep, s
constexpr double kG = 9.81;

TEST(HuntCrossleyLaw, DefaultsAreTable3AndValidate) {
  const HuntCrossleyParams p;
  EXPECT_EQ(p.k_v, 8.9e5);
  EXPECT_EQ(p.delta_v, 4.6e3);
  EXPECT_EQ(p.n, 1.5);
  EXPECT_EQ(p.alpha1, 260.0);
  EXPECT_EQ(p.alpha2, 0.6);
  EXPECT_EQ(p.alpha3, 0.018);
  EXPECT_EQ(p.beta, 0.5);
  EXPECT_NO_THROW(p.validate());
}

TEST(HuntCrossleyLaw, BadParamsThrowNamingTheKey) {
  auto expectThrow = [](HuntCrossleyParams p, const std::string& key) {
    try {
      p.validate();
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  HuntCrossleyParams p;
  p.k_v = 0.0;
  expectThrow(p, "k_v");
  p = {};
  p.delta_v = -1.0;
  expectThrow(p, "delta_v");
  p = {};
  p.n = NAN;
  expectThrow(p, "n =");
  p = {};
  p.alpha1 = -260.0;
  expectThrow(p, "alpha1");
  p = {};
  p.beta = 0.0;
  expectThrow(p, "beta");
  LuGreState s;
  EXPECT_THROW(engine::huntCrossleyLuGre(HuntCrossleyParams{}, -1e-3, 0.0, 0.0, 0.0, &s),
               std::invalid_argument);
  EXPECT_THROW(engine::huntCrossleyLuGre(HuntCrossleyParams{}, NAN, 0.0, 0.0, kPlantDt, &s),
               std::invalid_argument);
}

TEST(HuntCrossleyLaw, NormalForceFormula) {
  const HuntCrossleyParams p;
  // F_n = k_v |y|^1.5 − δ_v |y|^1.5 ẏ at y = −3 mm: 146.25 N static; ẏ = −0.1 m/s
  // (pressing in) adds δ_v·|y|^1.5·0.1 = 0.0756 N. Exact arithmetic: 1e-12 relative.
  const double y = -0.003, y15 = std::pow(0.003, 1.5);
  EXPECT_NEAR(engine::huntCrossleyNormal(p, y, 0.0), 8.9e5 * y15, 1e-12 * 8.9e5 * y15);
  EXPECT_NEAR(engine::huntCrossleyNormal(p, y, -0.1), (8.9e5 + 4.6e3 * 0.1) * y15, 1e-10);
  EXPECT_LT(engine::huntCrossleyNormal(p, y, 0.1), engine::huntCrossleyNormal(p, y, 0.0));
  // No force out of contact.
  EXPECT_EQ(engine::huntCrossleyNormal(p, 0.0, -1.0), 0.0);
  EXPECT_EQ(engine::huntCrossleyNormal(p, 1e-3, -1.0), 0.0);
}

TEST(HuntCrossleyLaw, NoAdhesionOnFastRebound) {
  // k_v − δ_v ẏ < 0 for ẏ > k_v/δ_v = 193 m/s with Table 3; with a heavily
  // damped variant (δ_v = 1e7) already for ẏ > 0.089 m/s.
  HuntCrossleyParams p;
  EXPECT_EQ(engine::huntCrossleyNormal(p, -0.003, 300.0), 0.0);
  p.delta_v = 1e7;
  EXPECT_EQ(engine::huntCrossleyNormal(p, -0.003, 0.5), 0.0);
  LuGreState s;
  for (double yd : {0.1, 0.5, 2.0, 10.0}) {
    const HuntCrossleyForce f = engine::huntCrossleyLuGre(p, -0.003, yd, 0.3, kPlantDt, &s);
    EXPECT_GE(f.normal, 0.0);
    EXPECT_EQ(f.tangential, 0.0) << "friction without normal force at ydot " << yd;
  }
}

TEST(HuntCrossleyLaw, StaticPenetrationOf15KgOnOneFoot) {
  const HuntCrossleyParams p;
  const double load = 15.0 * kG;  // 147.15 N
  const double y = engine::huntCrossleyStaticPenetration(p, load);
  // (147.15 / 8.9e5)^(2/3) = 3.012 mm (the seed's "about 3 mm").
  EXPECT_NEAR(y, 3.012e-3, 1e-6);  // 1 µm: the printed digits
  EXPECT_NEAR(engine::huntCrossleyNormal(p, -y, 0.0), load, 1e-9 * load);
}

/// Run the law at a fixed penetration for `seconds` with constant slip.
HuntCrossleyForce slide(double xd, double seconds, LuGreState* s, double dt = kPlantDt) {
  const HuntCrossleyParams p;
  HuntCrossleyForce f;
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) f = engine::huntCrossleyLuGre(p, -0.003, 0.0, xd, dt, s);
  return f;
}

TEST(HuntCrossleyLaw, SteadySlidingApproachesBetaTimesNormal) {
  const HuntCrossleyParams p;
  for (double xd : {1e-3, 0.01, 0.1, 1.0, -0.1, -1.0}) {
    LuGreState s;
    // Time constant β/(α1|ẋ|) = 1.9 ms/|ẋ|: 40 of them.
    const HuntCrossleyForce f = slide(xd, 40.0 * p.beta / (p.alpha1 * std::abs(xd)), &s);
    const double ratio = f.tangential / f.normal;
    // Steady state −sign(ẋ)(β + α3|ẋ|); residual e^-40 ≈ 4e-18: 1e-9 for rounding.
    EXPECT_NEAR(ratio, -std::copysign(p.beta + p.alpha3 * std::abs(xd), xd), 1e-9) << xd;
    EXPECT_NEAR(s.rho, std::copysign(p.beta / p.alpha1, xd), 1e-12) << xd;
    // Friction opposes the slip.
    EXPECT_LT(f.tangential * xd, 0.0) << xd;
  }
  // Slow sliding: F_t / F_n → β (within α3|ẋ| = 1.8e-5 at 1 mm/s), after
  // 40 s = 21 time constants (1.9 s at 1 mm/s).
  LuGreState s;
  const HuntCrossleyForce f = slide(1e-3, 40.0, &s);
  EXPECT_NEAR(-f.tangential / f.normal, p.beta, 2e-5);
}

TEST(HuntCrossleyLaw, StictionIsABristleSpring) {
  const HuntCrossleyParams p;
  LuGreState s{1e-3};
  const HuntCrossleyForce f = engine::huntCrossleyLuGre(p, -0.003, 0.0, 0.0, kPlantDt, &s);
  // ẋ = 0: ρ frozen, F_t = α1 ρ F_n (force on the foot −α1 ρ F_n, pulling it back).
  EXPECT_EQ(s.rho, 1e-3);
  EXPECT_NEAR(f.tangential, -p.alpha1 * 1e-3 * f.normal, 1e-10);  // rounding of 38 N
  // Out of contact the bristles unload.
  engine::huntCrossleyLuGre(p, 1e-4, 0.0, 0.5, kPlantDt, &s);
  EXPECT_EQ(s.rho, 0.0);
}

/// RK4 reference of ρ̇ = ẋ − (α1/β)|ẋ|ρ over dt with `n` substeps, with the
/// integral of ρ as a second state (İ = ρ) for the step mean.
double rk4Rho(double rho, double xd, double dt, int n, double* mean) {
  const HuntCrossleyParams p;
  const double c = p.alpha1 / p.beta * std::abs(xd);
  auto f = [&](double r) { return xd - c * r; };
  const double h = dt / n;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r1 = rho, k1 = f(r1);
    const double r2 = rho + 0.5 * h * k1, k2 = f(r2);
    const double r3 = rho + 0.5 * h * k2, k3 = f(r3);
    const double r4 = rho + h * k3, k4 = f(r4);
    integral += h / 6.0 * (r1 + 2 * r2 + 2 * r3 + r4);
    rho += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  *mean = integral / dt;
  return rho;
}

TEST(HuntCrossleyLaw, ExactBristleUpdateMatchesFineRk4) {
  const HuntCrossleyParams p;
  for (double xd : {0.0, 1e-4, 0.05, 0.3, 2.0, -2.0}) {
    for (double rho0 : {0.0, 1.5e-3, -1.9e-3}) {
      double mean = 0.0, mean_ref = 0.0;
      const double rho1 = engine::lugreAdvance(p, rho0, xd, kPlantDt, &mean);
      const double ref = rk4Rho(rho0, xd, kPlantDt, 2000, &mean_ref);
      // RK4 with 2000 substeps (c h <= 2.6e-4): truncation ~1e-20 m, rounding
      // of 2000 additions ~1e-16 m. Tolerance ~10x the rounding.
      EXPECT_NEAR(rho1, ref, 1e-15) << xd << " " << rho0;
      EXPECT_NEAR(mean, mean_ref, 1e-15) << xd << " " << rho0;
    }
  }
}

TEST(HuntCrossleyLaw, BristleUpdateStableForFastSlipAtHalfMillisecond) {
  // ẋ = 2 m/s: c dt = 520 · 2 · 5e-4 = 0.52; 20 m/s: c dt = 5.2 (explicit
  // Euler overshoots at > 1, diverges at > 2). Start from a full reversal
  // ρ = −β/α1: ρ must move monotonically to +β/α1 without overshoot.
  const HuntCrossleyParams p;
  const double rho_ss = p.beta / p.alpha1;
  for (double xd : {2.0, 20.0}) {
    LuGreState s{-rho_ss};
    double prev = s.rho;
    HuntCrossleyForce f;
    for (int i = 0; i < 200; ++i) {
      f = engine::huntCrossleyLuGre(p, -0.003, 0.0, xd, kPlantDt, &s);
      EXPECT_GE(s.rho, prev) << "not monotonic at step " << i;
      EXPECT_LE(s.rho, rho_ss * (1 + 1e-12)) << "overshoot at step " << i;
      // |F_t/F_n| <= α1 ρ_ss + α2 · max |ρ̇| + α3 |ẋ| with |ρ̇| <= 2|ẋ|.
      EXPECT_LE(std::abs(f.tangential / f.normal), p.beta + 2.0 * p.alpha2 * xd + p.alpha3 * xd);
      prev = s.rho;
    }
    EXPECT_NEAR(s.rho, rho_ss, 1e-12);
    EXPECT_NEAR(-f.tangential / f.normal, p.beta + p.alpha3 * xd, 1e-9);
  }
}

}  // namespace
}  // namespace fivelink::testing
