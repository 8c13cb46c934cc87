// The one counting rule (gait/steps_to_converge.h) on a known affine map:
// with φ2(1) = −c and Δζ² = r, ζ0_k² − ζ0*² = r^k (ζ0_0² − ζ0*²) exactly, so
// the touchdowns to come within tol of ζ0* from k·ζ0* have a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/steps_to_converge.h"

namespace fivelink::gait {
namespace {

PoincareMap affine(double r, double phi2_1) {
  PoincareMap m;
  m.delta_zeta_sq = r;
  m.phi2_1 = phi2_1;
  m.phi2_max = 0.0;  // ζ² margin Δζ²η > 0 for every η > 0
  return m;
}

/// Closed form: the least k with 1 − sqrt(1 − (1 − s²) r^k) ≤ tol, from s < 1.
int closedForm(double r, double s, double tol) {
  const double need = (1.0 - (1.0 - tol) * (1.0 - tol)) / (1.0 - s * s);
  return static_cast<int>(std::ceil(std::log(need) / std::log(r) - 1e-12));
}

TEST(StepsToConverge, FirstIndexAfterWhichTheSequenceStaysInside) {
  EXPECT_EQ(stepsToConverge({}, 1.0, 0.02), -1);
  EXPECT_EQ(stepsToConverge({1.0, 1.0}, 0.0, 0.02), -1);
  EXPECT_EQ(stepsToConverge({1.0, 1.01, 0.99}, 1.0, 0.02), 0);
  EXPECT_EQ(stepsToConverge({0.8, 0.9, 0.99, 1.0}, 1.0, 0.02), 2);
  // Leaves and re-enters: counted from the last entry.
  EXPECT_EQ(stepsToConverge({0.8, 0.99, 0.95, 0.99, 1.0}, 1.0, 0.02), 3);
  EXPECT_EQ(stepsToConverge({0.8, 0.9, 0.95}, 1.0, 0.02), -1);
}

TEST(StepsToReconverge, CountsTouchdownsAfterTheFirstDifferenceFromTheUndisturbedRun) {
  const std::vector<double> u = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  // Pushed before touchdown 2: 2 and 3 outside 2 %, back from 4 on, which is
  // 3 touchdowns after the disturbance first showed (k_d = 2, counted from 1).
  EXPECT_EQ(stepsToReconverge({1.0, 1.0, 0.9, 0.95, 0.99, 1.0}, u, 1.0, 0.02), 3);
  // A disturbance that stays inside the band: 0.
  EXPECT_EQ(stepsToReconverge({1.0, 1.0, 0.99, 1.0, 1.0, 1.0}, u, 1.0, 0.02), 0);
  // Not back by the end: -1.
  EXPECT_EQ(stepsToReconverge({1.0, 1.0, 0.9, 0.9, 0.9, 0.9}, u, 1.0, 0.02), -1);
  // A change from the first touchdown (e.g. sensor noise from t = 0).
  EXPECT_EQ(stepsToReconverge({1.0, 0.9, 1.0, 1.0}, u, 1.0, 0.02), 2);
  // Undisturbed: 0. Before the disturbance, the sequence may be anywhere
  // (a start away from the fixed point is not counted).
  EXPECT_EQ(stepsToReconverge(u, u, 1.0, 0.02), 0);
  const std::vector<double> start_off = {0.8, 0.95, 1.0, 1.0, 1.0};
  EXPECT_EQ(stepsToReconverge({0.8, 0.95, 1.0, 0.9, 1.0}, start_off, 1.0, 0.02), 2);
  // Longer than the undisturbed sequence: the difference starts where it ends.
  EXPECT_EQ(stepsToReconverge({1.0, 1.0, 1.0, 0.9, 1.0}, {1.0, 1.0, 1.0}, 1.0, 0.02), 2);
}

TEST(StepsToConverge, AffineMapMatchesTheClosedForm) {
  for (double r : {0.3, 0.5, 0.58, 0.7, 0.81}) {
    const PoincareMap m = affine(r, -27.8);
    const double star = std::sqrt(r * m.fixedPoint());
    const std::vector<double> z = predictedZeta0(m, 0.8, 60);
    ASSERT_EQ(z.size(), 61u);
    EXPECT_DOUBLE_EQ(z[0], 0.8 * star);
    for (size_t k = 0; k < z.size(); ++k)  // ζ0² error shrinks by exactly r per touchdown
      EXPECT_NEAR(z[k] * z[k] - star * star, std::pow(r, k) * (0.64 - 1.0) * star * star, 1e-9 * star * star);
    for (double tol : {0.01, 0.02, 0.05}) {
      const PredictedSteps p = predictedSteps(m, 0.8, tol);
      EXPECT_FALSE(p.left_domain);
      EXPECT_EQ(p.steps, closedForm(r, 0.8, tol)) << "r " << r << " tol " << tol;
    }
  }
  // The thresholds of "4 steps from 0.8 zeta0*": r <= 0.49 (1 %), 0.58 (2 %), 0.72 (5 %).
  EXPECT_EQ(predictedSteps(affine(0.48, -27.8), 0.8, 0.01).steps, 4);
  EXPECT_EQ(predictedSteps(affine(0.50, -27.8), 0.8, 0.01).steps, 5);
  EXPECT_EQ(predictedSteps(affine(0.57, -27.8), 0.8, 0.02).steps, 4);
  EXPECT_EQ(predictedSteps(affine(0.59, -27.8), 0.8, 0.02).steps, 5);
  EXPECT_EQ(predictedSteps(affine(0.72, -27.8), 0.8, 0.05).steps, 4);
  EXPECT_EQ(predictedSteps(affine(0.73, -27.8), 0.8, 0.05).steps, 5);
}

TEST(StepsToConverge, LeavingTheDomainIsNoConvergence) {
  PoincareMap m = affine(0.8, -27.8);
  m.friction_eta_lo = 0.9 * m.fixedPoint();  // the 0.8 zeta0* start is outside D_p
  const PredictedSteps p = predictedSteps(m, 0.8, 0.02);
  EXPECT_TRUE(p.left_domain);
  EXPECT_EQ(p.steps, -1);
  EXPECT_EQ(predictedZeta0(m, 0.8, 10).size(), 1u);
}

}  // namespace
}  // namespace fivelink::gait
