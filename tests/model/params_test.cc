#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model/params.h"

namespace fivelink::model {
namespace {

using ::testing::HasSubstr;

TEST(Params, NamedSetsMatchSeedTables) {
  const PhysicalParams mw = namedParams("muwu2004");
  EXPECT_DOUBLE_EQ(mw.torso.mass, 14.79);
  EXPECT_DOUBLE_EQ(mw.leg[0].thigh.length, 0.302);
  EXPECT_DOUBLE_EQ(mw.leg[1].shank.com, 0.189);
  const PhysicalParams dh = namedParams("dehghani");
  EXPECT_NEAR(dh.totalMass(), 15.0, 1e-12);  // seed 002 §5: 15 kg
  // Uniform rods: I = m l^2 / 12 to the 3 digits of seed 002 Table 1.
  EXPECT_NEAR(dh.torso.inertia, dh.torso.mass * std::pow(dh.torso.length, 2) / 12, 1e-3);
  EXPECT_NEAR(dh.leg[0].thigh.inertia, 2.0 * 0.16 / 12, 1e-3);
  EXPECT_NEAR(dh.leg[0].shank.inertia, 1.0 * 0.25 / 12, 1e-3);
}

TEST(Params, RabbitMatchesChevallereauTable) {
  // Chevallereau et al. 2003 Table 1: 12 + 2 (6.8 + 3.2) = 32 kg; the table's
  // COMs (femur 0.11 m below the hip, tibia 0.24 m below the knee) measured
  // from this struct's ends (thigh from the knee, shank from the foot).
  const PhysicalParams r = namedParams("rabbit");
  EXPECT_NEAR(r.totalMass(), 32.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.torso.com, 0.24);
  EXPECT_NEAR(r.leg[0].thigh.com, 0.40 - 0.11, 1e-15);
  EXPECT_NEAR(r.leg[1].shank.com, 0.40 - 0.24, 1e-15);
  // Chain form, left stance: d2 from the knee, swing thigh d4 from the hip,
  // swing shank d5 from the knee (docs/conventions.md).
  const ChainParams c = ChainParams::fromPhysical(r, Leg::kLeft);
  EXPECT_NEAR(c.d[1], 0.29, 1e-15);
  EXPECT_NEAR(c.d[3], 0.11, 1e-15);
  EXPECT_NEAR(c.d[4], 0.24, 1e-15);
  EXPECT_DOUBLE_EQ(c.I[2], 1.33);
}

TEST(Params, ChainComDistancesWalkSwingLegTopDown) {
  // docs/conventions.md "Centre-of-mass distances": swing leg walked top-down,
  // d4 = 0.302 − 0.236, d5 = 0.332 − 0.189.
  const ChainParams c = ChainParams::fromPhysical(namedParams("muwu2004"), Leg::kLeft);
  EXPECT_NEAR(c.d[0], 0.189, 1e-15);
  EXPECT_NEAR(c.d[1], 0.236, 1e-15);
  EXPECT_NEAR(c.d[2], 0.282, 1e-15);
  EXPECT_NEAR(c.d[3], 0.066, 1e-15);
  EXPECT_NEAR(c.d[4], 0.143, 1e-15);
}

TEST(Params, AsymmetricLegsSwapWithStance) {
  PhysicalParams p = namedParams("dehghani");
  p.leg[1].thigh.mass = 3.0;
  const ChainParams left = ChainParams::fromPhysical(p, Leg::kLeft);
  const ChainParams right = ChainParams::fromPhysical(p, Leg::kRight);
  EXPECT_DOUBLE_EQ(left.m[3], 3.0);   // right thigh swings
  EXPECT_DOUBLE_EQ(right.m[1], 3.0);  // right thigh stands
}

TEST(Params, NaNParameterGivesNamedError) {
  PhysicalParams p = namedParams("dehghani");
  p.leg[1].shank.inertia = std::numeric_limits<double>::quiet_NaN();
  try {
    p.validate();
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("right_shank.inertia"));
    EXPECT_THAT(e.what(), HasSubstr("dehghani"));
  }
}

TEST(Params, ComBeyondLinkRejected) {
  PhysicalParams p = namedParams("muwu2004");
  p.torso.com = 0.6;  // longer than the 0.486 m torso
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_THROW(namedParams("atlas"), std::invalid_argument);
}

TEST(Params, MismatchScalesOnlyTheBelievedModel) {
  const PhysicalParams p = namedParams("muwu2004");
  Mismatch mm;
  mm.torso.inertia = 1.4;
  mm.thigh[0].length = 1.1;
  const PhysicalParams q = applyMismatch(p, mm);
  EXPECT_NEAR(q.torso.inertia, 1.4 * p.torso.inertia, 1e-15);
  EXPECT_NEAR(q.leg[0].thigh.length, 1.1 * p.leg[0].thigh.length, 1e-15);
  EXPECT_DOUBLE_EQ(q.leg[1].thigh.length, p.leg[1].thigh.length);
  mm.torso.mass = -1.0;
  EXPECT_THROW(applyMismatch(p, mm), std::invalid_argument);
}

}  // namespace
}  // namespace fivelink::model
