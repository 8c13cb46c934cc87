// The MJCF plants and the parameter structs describe the same robot: masses,
// inertias, lengths and COMs, plus the MJCF conventions the
// engine relies on (motors, no ctrlrange, no limits, feet).
#include <cmath>

#include "engine_fixture.h"
#include "model/params.h"

namespace fivelink::testing {
namespace {

using engine::Link;
using engine::Plant;
using model::Leg;

// Values are parsed from decimal text and the swing-side COMs are differences
// (l − com) of such values: residuals are ~1e-16; 1e-12 is far from any
// physical error.
constexpr double kTol = 1e-12;

class MjcfParamsTest : public EngineTest, public ::testing::WithParamInterface<int> {};

TEST_P(MjcfParamsTest, InertialsAndGeometryMatchParams) {
  const std::string set = kPlants[GetParam()][0], contact = kPlants[GetParam()][1];
  const Plant plant = Plant::fromNamed(set, contact);
  const mjModel* m = plant.model();
  const model::PhysicalParams p = model::namedParams(set);
  auto check = [&](Link link, const model::LinkParams& lp, double ipos_z, const char* what) {
    const int b = plant.bodyId(link);
    EXPECT_NEAR(m->body_mass[b], lp.mass, kTol) << what;
    EXPECT_NEAR(m->body_inertia[3 * b + 1], lp.inertia, kTol) << what << " Iyy";
    EXPECT_GT(m->body_inertia[3 * b + 0], 0.0) << what;
    EXPECT_GT(m->body_inertia[3 * b + 2], 0.0) << what;
    EXPECT_NEAR(m->body_ipos[3 * b + 0], 0.0, kTol) << what;
    EXPECT_NEAR(m->body_ipos[3 * b + 1], 0.0, kTol) << what;
    EXPECT_NEAR(m->body_ipos[3 * b + 2], ipos_z, kTol) << what << " COM";
    // Principal axes aligned with the body frame (identity iquat).
    EXPECT_NEAR(std::abs(m->body_iquat[4 * b]), 1.0, kTol) << what;
  };
  check(Link::kTorso, p.torso, p.torso.com, "torso");
  for (int k = 0; k < 2; ++k) {
    const auto& lp = p.leg[k];
    check(k == 0 ? Link::kLeftThigh : Link::kRightThigh, lp.thigh,
          -(lp.thigh.length - lp.thigh.com), "thigh");
    check(k == 0 ? Link::kLeftShank : Link::kRightShank, lp.shank,
          -(lp.shank.length - lp.shank.com), "shank");
    EXPECT_NEAR(plant.thighLength(static_cast<Leg>(k)), lp.thigh.length, kTol);
    EXPECT_NEAR(plant.shankLength(static_cast<Leg>(k)), lp.shank.length, kTol);
  }
  // Torso length: the torso capsule ends at the torso tip.
  const int tg = mj_name2id(m, mjOBJ_GEOM, "torso");
  ASSERT_GE(tg, 0);
  EXPECT_NEAR(m->geom_pos[3 * tg + 2] + m->geom_size[3 * tg + 1], p.torso.length, 1e-9);
  // Gravity.
  EXPECT_NEAR(m->opt.gravity[2], -p.gravity, kTol);
  // Mass: exact without feet; muwu2004 feet < 1 % of the total.
  const double feet = plant.totalMass() - p.totalMass();
  if (plant.hasAnkles()) {
    EXPECT_GT(feet, 0.0);
    EXPECT_LT(feet, 0.01 * plant.totalMass());
  } else {
    EXPECT_NEAR(feet, 0.0, kTol);
    EXPECT_LE(plant.footRadius(), 0.005 + 1e-15);
  }
}

TEST_P(MjcfParamsTest, MotorsNoClippingNoLimits) {
  const Plant plant = Plant::fromNamed(kPlants[GetParam()][0], kPlants[GetParam()][1]);
  const mjModel* m = plant.model();
  EXPECT_EQ(m->nu, plant.hasAnkles() ? 6 : 4);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_EQ(m->actuator_ctrllimited[a], 0) << "hidden ctrl clipping on actuator " << a;
    EXPECT_EQ(m->actuator_forcelimited[a], 0);
    EXPECT_EQ(m->actuator_gear[6 * a], 1.0);
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
  }
  for (int j = 0; j < m->njnt; ++j) EXPECT_EQ(m->jnt_limited[j], 0);
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_EQ(m->dof_damping[i], 0.0);
    EXPECT_EQ(m->dof_armature[i], 0.0);
    EXPECT_EQ(m->dof_frictionloss[i], 0.0);
  }
  // Every geom shares the contact parameters (no silent mixing).
  for (int g = 1; g < m->ngeom; ++g) {
    for (int r = 0; r < 2; ++r) EXPECT_EQ(m->geom_solref[2 * g + r], m->geom_solref[r]);
    for (int r = 0; r < 5; ++r) EXPECT_EQ(m->geom_solimp[5 * g + r], m->geom_solimp[r]);
    EXPECT_EQ(m->geom_friction[3 * g], m->geom_friction[0]);
  }
  EXPECT_EQ(plant.numSteps(), 4);
  EXPECT_GE(m->vis.global.offwidth, 960);
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "side"), 0);
}

INSTANTIATE_TEST_SUITE_P(Plants, MjcfParamsTest, ::testing::Range(0, 4));

}  // namespace
}  // namespace fivelink::testing
