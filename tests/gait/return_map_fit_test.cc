// The measured return map (gait/return_map_fit.h): ζ(k+1) = a + b ζ(k) by
// least squares over the tail, its fixed point a/(1 − b) and rate b, and
// steps_to_converge against that fixed point, on sequences of known shape.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gait/return_map_fit.h"

namespace fivelink::gait {
namespace {

/// ζ_k = star + (z0 − star) b^k, k = 0 .. n − 1, plus an optional alternating ripple.
std::vector<double> geometric(double star, double z0, double b, int n, double ripple = 0.0) {
  std::vector<double> z;
  for (int k = 0; k < n; ++k) z.push_back(star + (z0 - star) * std::pow(b, k) + ((k % 2) ? ripple : -ripple));
  return z;
}

TEST(ReturnMapFit, ConvergedSequenceGivesItsFixedPointRateAndCount) {
  // From 0.8 ζ* at rate 0.5: |ζ_k − ζ*| = 0.2·0.5^k ζ*, inside 2 % from k = 4.
  const std::vector<double> z = geometric(10.0, 8.0, 0.5, 25);
  const ReturnMapFit f = fitReturnMap(z);
  EXPECT_EQ(f.state, "converging");
  ASSERT_TRUE(f.rate && f.fixed_point && f.steps_to_converge);
  EXPECT_NEAR(*f.rate, 0.5, 1e-9);
  EXPECT_NEAR(*f.fixed_point, 10.0, 1e-9);
  EXPECT_LT(*f.rate_se, 1e-6);
  EXPECT_EQ(*f.steps_to_converge, 4);
  EXPECT_TRUE(f.reason.empty());
}

TEST(ReturnMapFit, MonotoneDriftStillMovingAtTheEndGivesNullWithTheReason) {
  // 36.28 falling monotonically at rate 0.97 towards 34.415, 12 touchdowns:
  // the last step still moves ζ0 by 0.04 and the end is 3.8 % above ζ*.
  const std::vector<double> z = geometric(34.415, 36.28, 0.97, 13);
  ASSERT_NEAR(z[11] - z[12], 0.04, 0.001);
  const ReturnMapFit f = fitReturnMap(z);
  EXPECT_EQ(f.state, "converging");
  ASSERT_TRUE(f.rate && f.fixed_point);
  EXPECT_GT(*f.rate, 0.0);
  EXPECT_LT(*f.rate, 1.0);
  EXPECT_NEAR(*f.rate, 0.97, 1e-6);
  EXPECT_NEAR(*f.fixed_point, 34.415, 1e-4);
  EXPECT_FALSE(f.steps_to_converge);
  EXPECT_NE(f.reason.find("outside the 2 % band"), std::string::npos) << f.reason;
  ASSERT_TRUE(f.steps_more);
  // 0.97^m · drift ≤ 2 %: the closed form of the touchdowns still needed.
  EXPECT_EQ(*f.steps_more, static_cast<int>(std::ceil(std::log(0.02 / *f.remaining_drift) / std::log(0.97))));
}

TEST(ReturnMapFit, NoisyDriftKeepsTheRateInsideItsStandardError) {
  std::vector<double> z = geometric(33.0, 36.28, 0.9, 13);
  const double noise[] = {0, 0.004, -0.003, 0.002, -0.004, 0.001, 0.003, -0.002, 0.0, 0.002, -0.001, 0.003, -0.002};
  for (size_t k = 0; k < z.size(); ++k) z[k] += noise[k];
  const ReturnMapFit f = fitReturnMap(z);
  ASSERT_TRUE(f.rate && f.rate_se && f.fixed_point_se);
  EXPECT_GT(*f.rate_se, 0.0);
  EXPECT_LT(std::abs(*f.rate - 0.9), 4.0 * *f.rate_se + 1e-3);
  EXPECT_LT(std::abs(*f.fixed_point - 33.0), 4.0 * *f.fixed_point_se + 1e-2);
}

TEST(ReturnMapFit, OscillatingConvergentSequenceHasANegativeRate) {
  const std::vector<double> z = geometric(10.0, 12.0, -0.6, 20);
  const ReturnMapFit f = fitReturnMap(z);
  EXPECT_EQ(f.state, "oscillating");
  ASSERT_TRUE(f.rate && f.fixed_point && f.steps_to_converge);
  EXPECT_NEAR(*f.rate, -0.6, 1e-9);
  EXPECT_NEAR(*f.fixed_point, 10.0, 1e-9);
  // |ζ_k − ζ*| = 2·0.6^k ≤ 0.2 from k = 5.
  EXPECT_EQ(*f.steps_to_converge, 5);
}

TEST(ReturnMapFit, TwoCycleIsNotAFixedPoint) {
  // Alternating 9.5, 10.5 (a period-2 gait): b = −1, no fixed point claimed.
  const ReturnMapFit f = fitReturnMap(geometric(10.0, 10.0, 0.0, 12, 0.5));
  EXPECT_EQ(f.state, "oscillating_not_converging");
  EXPECT_FALSE(f.fixed_point);
  EXPECT_FALSE(f.steps_to_converge);
  EXPECT_FALSE(f.reason.empty());
}

TEST(ReturnMapFit, DivergingSequenceHasNoFixedPoint) {
  const ReturnMapFit f = fitReturnMap(geometric(10.0, 10.1, 1.3, 10));
  EXPECT_EQ(f.state, "diverging");
  ASSERT_TRUE(f.rate);
  EXPECT_NEAR(*f.rate, 1.3, 1e-9);
  EXPECT_FALSE(f.fixed_point);
  EXPECT_FALSE(f.steps_to_converge);
}

TEST(ReturnMapFit, ConstantSequenceIsConvergedWithoutARate) {
  const ReturnMapFit f = fitReturnMap(std::vector<double>(10, 7.5));
  EXPECT_EQ(f.state, "constant");
  EXPECT_FALSE(f.rate);
  ASSERT_TRUE(f.fixed_point && f.steps_to_converge);
  EXPECT_DOUBLE_EQ(*f.fixed_point, 7.5);
  EXPECT_EQ(*f.steps_to_converge, 0);
}

TEST(ReturnMapFit, NoiseFloorTailGivesNoRateButTheMeanAsFixedPoint) {
  // Converged to 1e-5 relative jitter with no memory: any slope fits it.
  const double jitter[] = {1, -1, -1, 1, 1, 1, -1, 1, -1, -1, 1, -1};
  std::vector<double> z;
  for (double j : jitter) z.push_back(10.0 + 1e-4 * j);
  const ReturnMapFit f = fitReturnMap(z);
  EXPECT_EQ(f.state, "rate_not_measurable");
  EXPECT_FALSE(f.rate);
  ASSERT_TRUE(f.fixed_point && f.steps_to_converge);
  EXPECT_NEAR(*f.fixed_point, 10.0, 1e-4);
  EXPECT_EQ(*f.steps_to_converge, 0);
}

TEST(ReturnMapFit, AnAlternationAtTheEnginesResolutionIsSettledNotDiverging) {
  // The last 14 touchdowns of the HZD walk on the dehghani robot (30 steps):
  // a consistent, slowly growing alternation of 4e-5 relative, which a fit
  // reads as rate -1.29 ("no attracting fixed point") with a small standard
  // error. It is the engine's resolution of zeta0, far inside the 2 % band.
  const std::vector<double> z = {9.816635, 9.816527, 9.816512, 9.816465, 9.816497, 9.816444, 9.816507,
                                 9.816423, 9.816530, 9.816392, 9.816569, 9.816342, 9.816634, 9.816259};
  const ReturnMapFit f = fitReturnMap(z);
  EXPECT_EQ(f.state, "rate_not_measurable") << f.reason;
  EXPECT_FALSE(f.rate);
  ASSERT_TRUE(f.fixed_point && f.steps_to_converge);
  EXPECT_NEAR(*f.fixed_point, 9.8165, 1e-3);
  EXPECT_EQ(*f.steps_to_converge, 0);
  ReturnMapOptions no_floor;
  no_floor.noise_floor_rel = 0.0;
  EXPECT_EQ(fitReturnMap(z, no_floor).state, "oscillating_not_converging");
}

TEST(ReturnMapFit, TooFewTouchdownsSayHowMany) {
  const ReturnMapFit f = fitReturnMap({8.0, 9.0, 9.5, 9.8});
  EXPECT_EQ(f.state, "too_few_touchdowns");
  EXPECT_EQ(f.pairs, 2);
  EXPECT_FALSE(f.fixed_point);
  EXPECT_FALSE(f.steps_to_converge);
  EXPECT_NE(f.reason.find("needs 4"), std::string::npos) << f.reason;
}

TEST(ReturnMapFit, TheTailStartsWhereTheOptionsSay) {
  // A jump at index 6 (a stair): fitted from there, the first map is ignored.
  std::vector<double> z = geometric(10.0, 8.0, 0.5, 6);
  const std::vector<double> after = geometric(12.0, 10.0, 0.4, 14);
  z.insert(z.end(), after.begin(), after.end());
  ReturnMapOptions o;
  o.first = 6;
  const ReturnMapFit f = fitReturnMap(z, o);
  ASSERT_TRUE(f.rate && f.fixed_point);
  EXPECT_NEAR(*f.rate, 0.4, 1e-9);
  EXPECT_NEAR(*f.fixed_point, 12.0, 1e-9);
}

TEST(ReturnMapFit, APushMidRunIsLeftOutOfTheSettledTail) {
  // Converged at 10 with measurement noise, then pushed to 16 at index 4,
  // recovering at rate 0.8: the pair across the push is not a sample of the
  // map, and the tail starts after it.
  std::vector<double> z = {10.0, 10.001, 9.999, 10.0};
  const std::vector<double> after = geometric(10.0, 16.0, 0.8, 22);
  z.insert(z.end(), after.begin(), after.end());
  for (size_t k = 0; k < z.size(); ++k) z[k] += (k % 3 == 0 ? 1e-3 : -5e-4);
  const ReturnMapFit f = fitReturnMap(z);
  ASSERT_TRUE(f.rate && f.fixed_point);
  EXPECT_GE(f.first, 4);
  EXPECT_NEAR(*f.rate, 0.8, 0.01);
  EXPECT_NEAR(*f.fixed_point, 10.0, 0.01);
  // The whole run as one map would be far off.
  ReturnMapOptions whole;
  whole.min_pairs = static_cast<int>(z.size()) - 3;  // no room to choose a later start
  const ReturnMapFit g = fitReturnMap(z, whole);
  ASSERT_TRUE(g.rate);
  EXPECT_GT(std::abs(*g.rate - 0.8), 0.05);
}

}  // namespace
}  // namespace fivelink::gait
