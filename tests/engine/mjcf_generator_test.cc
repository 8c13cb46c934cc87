// The plants generated from the robot files are the hand-written MJCF plants
// they replace (copies kept in tests/fixtures/mjcf/): every number of the
// compiled models that enters the dynamics, the contacts or the state maps is
// bit-identical, and so are the names and their order. A planted 5 % thigh
// mass change in a copied MJCF is reported by compareModelWithRobot (`fivelink
// check-model`).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <mujoco/mujoco.h>

#include "engine/mjcf_generator.h"
#include "engine/mjcf_robot_check.h"
#include "engine/mjcf_text_model.h"
#include "engine/mujoco_runtime.h"
#include "model/robot_file.h"

namespace fivelink::engine {
namespace {

const std::filesystem::path kFixtures = std::filesystem::path(FIVELINK_TEST_SOURCE_DIR) / "tests/fixtures/mjcf";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// n values of a and b are equal bit for bit.
template <class T>
void expectSame(const T* a, const T* b, int n, const std::string& what) {
  for (int i = 0; i < n; ++i) EXPECT_EQ(std::memcmp(a + i, b + i, sizeof(T)), 0) << what << "[" << i << "] " << a[i] << " vs " << b[i];
}

class GeneratedPlant : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(GeneratedPlant, CompilesToTheHandWrittenModel) {
  const auto [robot, contact] = GetParam();
  const ModelPtr want = loadModel((kFixtures / (std::string(robot) + "_" + contact + ".xml")).string());
  const ModelPtr got = compileModelFromText(generateMjcf(model::loadRobot(robot), contact), robot);
  const mjModel* a = want.get();
  const mjModel* b = got.get();
  ASSERT_EQ(a->nq, b->nq);
  ASSERT_EQ(a->nv, b->nv);
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->njnt, b->njnt);
  ASSERT_EQ(a->ngeom, b->ngeom);
  ASSERT_EQ(a->nsite, b->nsite);
  ASSERT_EQ(a->nu, b->nu);
  ASSERT_EQ(a->nkey, b->nkey);
  EXPECT_EQ(a->nconmax, b->nconmax);
  EXPECT_EQ(a->njmax, b->njmax);
  EXPECT_EQ(a->nstack, b->nstack);
  expectSame(&a->opt.timestep, &b->opt.timestep, 1, "timestep");
  expectSame(a->opt.gravity, b->opt.gravity, 3, "gravity");
  expectSame(&a->opt.impratio, &b->opt.impratio, 1, "impratio");
  expectSame(&a->opt.tolerance, &b->opt.tolerance, 1, "tolerance");
  EXPECT_EQ(a->opt.iterations, b->opt.iterations);
  EXPECT_EQ(a->opt.cone, b->opt.cone);
  EXPECT_EQ(a->opt.integrator, b->opt.integrator);
  EXPECT_EQ(a->opt.solver, b->opt.solver);
  for (int i = 0; i < a->nbody; ++i) EXPECT_STREQ(mj_id2name(a, mjOBJ_BODY, i) ?: "", mj_id2name(b, mjOBJ_BODY, i) ?: "");
  for (int i = 0; i < a->njnt; ++i) EXPECT_STREQ(mj_id2name(a, mjOBJ_JOINT, i), mj_id2name(b, mjOBJ_JOINT, i));
  for (int i = 0; i < a->ngeom; ++i) EXPECT_STREQ(mj_id2name(a, mjOBJ_GEOM, i), mj_id2name(b, mjOBJ_GEOM, i));
  for (int i = 0; i < a->nsite; ++i) EXPECT_STREQ(mj_id2name(a, mjOBJ_SITE, i), mj_id2name(b, mjOBJ_SITE, i));
  for (int i = 0; i < a->nu; ++i) EXPECT_STREQ(mj_id2name(a, mjOBJ_ACTUATOR, i), mj_id2name(b, mjOBJ_ACTUATOR, i));
  const int nb = a->nbody;
  expectSame(a->body_parentid, b->body_parentid, nb, "body_parentid");
  expectSame(a->body_pos, b->body_pos, 3 * nb, "body_pos");
  expectSame(a->body_quat, b->body_quat, 4 * nb, "body_quat");
  expectSame(a->body_ipos, b->body_ipos, 3 * nb, "body_ipos");
  expectSame(a->body_iquat, b->body_iquat, 4 * nb, "body_iquat");
  expectSame(a->body_mass, b->body_mass, nb, "body_mass");
  expectSame(a->body_inertia, b->body_inertia, 3 * nb, "body_inertia");
  expectSame(a->body_invweight0, b->body_invweight0, 2 * nb, "body_invweight0");
  expectSame(a->jnt_type, b->jnt_type, a->njnt, "jnt_type");
  expectSame(a->jnt_axis, b->jnt_axis, 3 * a->njnt, "jnt_axis");
  expectSame(a->jnt_pos, b->jnt_pos, 3 * a->njnt, "jnt_pos");
  expectSame(a->jnt_limited, b->jnt_limited, a->njnt, "jnt_limited");
  expectSame(a->dof_armature, b->dof_armature, a->nv, "dof_armature");
  expectSame(a->dof_damping, b->dof_damping, a->nv, "dof_damping");
  expectSame(a->dof_frictionloss, b->dof_frictionloss, a->nv, "dof_frictionloss");
  expectSame(a->dof_invweight0, b->dof_invweight0, a->nv, "dof_invweight0");
  const int ng = a->ngeom;
  expectSame(a->geom_type, b->geom_type, ng, "geom_type");
  expectSame(a->geom_bodyid, b->geom_bodyid, ng, "geom_bodyid");
  expectSame(a->geom_contype, b->geom_contype, ng, "geom_contype");
  expectSame(a->geom_conaffinity, b->geom_conaffinity, ng, "geom_conaffinity");
  expectSame(a->geom_condim, b->geom_condim, ng, "geom_condim");
  expectSame(a->geom_priority, b->geom_priority, ng, "geom_priority");
  expectSame(a->geom_solref, b->geom_solref, mjNREF * ng, "geom_solref");
  expectSame(a->geom_solimp, b->geom_solimp, mjNIMP * ng, "geom_solimp");
  expectSame(a->geom_solmix, b->geom_solmix, ng, "geom_solmix");
  expectSame(a->geom_margin, b->geom_margin, ng, "geom_margin");
  expectSame(a->geom_gap, b->geom_gap, ng, "geom_gap");
  expectSame(a->geom_friction, b->geom_friction, 3 * ng, "geom_friction");
  expectSame(a->geom_pos, b->geom_pos, 3 * ng, "geom_pos");
  expectSame(a->geom_quat, b->geom_quat, 4 * ng, "geom_quat");
  // The flat foot's sole box is visual only (contype = conaffinity = 0): its
  // half-length 0.5 (toe - heel) is 1 ulp above the hand-written 0.075.
  for (int g = 0; g < ng; ++g) {
    const bool visual_only = a->geom_contype[g] == 0 && a->geom_conaffinity[g] == 0 && a->geom_type[g] == mjGEOM_BOX &&
                             a->geom_bodyid[g] != 0;
    for (int k = 0; k < 3; ++k) {
      if (visual_only) EXPECT_NEAR(a->geom_size[3 * g + k], b->geom_size[3 * g + k], 1e-15);
      else expectSame(a->geom_size + 3 * g + k, b->geom_size + 3 * g + k, 1, "geom_size");
    }
    if (!visual_only) expectSame(a->geom_rbound + g, b->geom_rbound + g, 1, "geom_rbound");
  }
  expectSame(a->site_bodyid, b->site_bodyid, a->nsite, "site_bodyid");
  expectSame(a->site_pos, b->site_pos, 3 * a->nsite, "site_pos");
  expectSame(a->actuator_trnid, b->actuator_trnid, 2 * a->nu, "actuator_trnid");
  expectSame(a->actuator_gear, b->actuator_gear, 6 * a->nu, "actuator_gear");
  expectSame(a->actuator_ctrllimited, b->actuator_ctrllimited, a->nu, "actuator_ctrllimited");
  expectSame(a->key_qpos, b->key_qpos, a->nq * a->nkey, "key_qpos");
}

INSTANTIATE_TEST_SUITE_P(RobotFiles, GeneratedPlant,
                         ::testing::Values(std::make_pair("dehghani", "rigid"), std::make_pair("dehghani", "soft"),
                                           std::make_pair("muwu2004", "rigid"), std::make_pair("muwu2004", "soft")));

TEST(CheckModel, GeneratedPlantMatchesItsRobotFile) {
  for (const char* robot : {"dehghani", "muwu2004", "rabbit"}) {
    const model::RobotDescription r = model::loadRobot(robot);
    const ModelPtr m = compileModelFromText(generateMjcf(r, "rigid"), robot);
    EXPECT_THAT(compareModelWithRobot(m.get(), robot, r), ::testing::IsEmpty()) << robot;
  }
}

TEST(CheckModel, ReportsAPlantedThighMassChange) {
  // A copied MJCF with the left thigh 5 % heavier (2.0 -> 2.1 kg).
  std::string xml = slurp(kFixtures / "dehghani_rigid.xml");
  const std::string from = R"(<joint name="l_hip"/>
        <inertial pos="0 0 -0.2" mass="2.0")";
  const auto at = xml.find(from);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, from.size(), R"(<joint name="l_hip"/>
        <inertial pos="0 0 -0.2" mass="2.1")");
  const ModelPtr m = compileModelFromText(xml, "heavy_thigh");
  const auto diffs = compareModelWithRobot(m.get(), "heavy_thigh", model::loadRobot("dehghani"));
  ASSERT_EQ(diffs.size(), 1u);
  EXPECT_EQ(diffs[0].link, "l_thigh");
  EXPECT_EQ(diffs[0].quantity, "mass");
  EXPECT_DOUBLE_EQ(diffs[0].robot, 2.0);
  EXPECT_DOUBLE_EQ(diffs[0].mjcf, 2.1);
  EXPECT_NEAR(diffs[0].relative(), 0.05, 1e-12);  // 0.1 / 2.0 up to the decimal rounding of 2.1
  // The plant's true model carries the MJCF's mass.
  EXPECT_DOUBLE_EQ(physicalParamsOfModel(m.get(), "heavy_thigh").leg[0].thigh.mass, 2.1);
}

TEST(MjcfText, CompileErrorNamesTheLabel) {
  try {
    compileModelFromText("<mujoco><worldbody><body></mujoco>", "broken.xml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot compile MJCF 'broken.xml'"));
  }
}

}  // namespace
}  // namespace fivelink::engine
