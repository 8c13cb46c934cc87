// MuJoCo (qpos, qvel) <-> analytic FloatingState for either stance leg, feet
// kinematics, and the joint-torque map.
#include <random>

#include "engine/dynamics_crosscheck.h"
#include "engine_fixture.h"
#include "model/chain_model.h"
#include "model/five_link_model.h"
#include "model/impact.h"

namespace fivelink::testing {
namespace {

using engine::Plant;
using model::Leg;
using model::Vec2;
using model::Vec5;

// Pure trigonometry on ~1 m lengths: round-off ~1e-15; 1e-12 gives margin.
constexpr double kMapTol = 1e-12;

class StateMapTest : public EngineTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(StateMapTest, RoundTripAndFeetForBothStanceLegs) {
  const std::string name = GetParam();
  Plant plant = Plant::fromNamed(name, "rigid");
  plant.setContactsEnabled(false);
  const model::FiveLinkModel fl(model::namedParams(name));
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    const Leg stance = k % 2 ? Leg::kRight : Leg::kLeft;
    const model::FloatingState s = engine::randomCheckState(rng, stance);
    plant.setState(s);
    const model::FloatingState r = plant.state(stance);
    EXPECT_EQ(r.stance, stance);
    EXPECT_LT((r.q() - s.q()).norm(), kMapTol);
    EXPECT_LT((r.v() - s.v()).norm(), kMapTol);
    // Base = the stance foot tip, in MuJoCo's own site position too.
    const int site = mj_name2id(plant.model(), mjOBJ_SITE, stance == Leg::kLeft ? "l_foot_tip" : "r_foot_tip");
    const mjtNum* xs = plant.data()->site_xpos + 3 * site;
    EXPECT_NEAR(xs[0], s.p_W_base.x(), kMapTol);
    EXPECT_NEAR(xs[2], s.p_W_base.y(), kMapTol);
    EXPECT_LT((plant.footPosition(stance) - s.p_W_base).norm(), kMapTol);
    EXPECT_LT((plant.footVelocity(stance) - s.v_W_base).norm(), kMapTol);
    // Swing foot: analytic floating model vs MuJoCo site position / velocity.
    const model::FloatingModel& fm = fl.floating(stance);
    const Leg swing = model::other(stance);
    const int ssite = mj_name2id(plant.model(), mjOBJ_SITE, swing == Leg::kLeft ? "l_foot_tip" : "r_foot_tip");
    const mjtNum* xw = plant.data()->site_xpos + 3 * ssite;
    const Vec2 p_sw = fm.swingFootPosition(s);
    EXPECT_NEAR(xw[0], p_sw.x(), kMapTol);
    EXPECT_NEAR(xw[2], p_sw.y(), kMapTol);
    mjtNum vel[6];
    mj_objectVelocity(plant.model(), plant.data(), mjOBJ_SITE, ssite, vel, 0);
    const Vec2 v_sw = fm.swingFootVelocity(s);
    EXPECT_NEAR(vel[3], v_sw.x(), 1e-11);
    EXPECT_NEAR(vel[5], v_sw.y(), 1e-11);
    EXPECT_LT((plant.footVelocity(swing) - v_sw).norm(), kMapTol);
    // The same MuJoCo state read with the other leg as base is the relabelled state:
    // θ' = E θ + d with E = antidiag(1), d = (−π, −π, 0, π, π) (seed 002 eq. 6).
    const model::FloatingState o = plant.state(swing);
    const Vec5 expect = model::relabelMatrix() * s.theta + model::relabelOffset();
    EXPECT_LT((o.theta - expect).norm(), kMapTol);
    EXPECT_LT((o.p_W_base - p_sw).norm(), kMapTol);
    // Torso COM from MuJoCo vs the analytic total COM.
    const mjtNum* com = plant.data()->subtree_com + 3 * plant.bodyId(engine::Link::kTorso);
    if (!plant.hasAnkles()) {
      const Vec2 c = fm.comPosition(s);
      EXPECT_NEAR(com[0], c.x(), kMapTol);
      EXPECT_NEAR(com[2], c.y(), kMapTol);
    }
  }
  expectNoWarnings(plant);
}

// Apply one joint torque through ctrl and map MuJoCo's qfrc_actuator to the
// analytic generalised forces: Q_a = J_fᵀ qfrc must equal (0, 0, S e_j). The
// stance ankle coordinate is a_s = ψ − θ1 with the foot pitch ψ held by the
// ground (∂a_s/∂θ1 = −1), the swing ankle PD is switched off.
TEST_P(StateMapTest, CtrlMatchesJointTorqueMapColumns) {
  const std::string name = GetParam();
  Plant plant = Plant::fromNamed(name, "rigid");
  plant.setContactsEnabled(false);
  plant.setSwingAnkleGains(0.0, 0.0);
  const mjModel* m = plant.model();
  const model::Mat5 S = model::jointTorqueMap();
  std::mt19937_64 rng(9);
  for (Leg stance : {Leg::kLeft, Leg::kRight}) {
    const model::FloatingState s = engine::randomCheckState(rng, stance);
    plant.setState(s);
    const char* sp = stance == Leg::kLeft ? "l_" : "r_";
    const char* wp = stance == Leg::kLeft ? "r_" : "l_";
    auto dof = [&](const std::string& j) { return m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, j.c_str())]; };
    for (int j = plant.hasAnkles() ? 0 : 1; j < 5; ++j) {
      Vec5 tau = Vec5::Zero();
      tau(j) = 1.0;
      plant.zeroCtrl();
      plant.setJointTorques(stance, tau);
      plant.forward();
      const mjtNum* f = plant.data()->qfrc_actuator;
      // J_fᵀ f for the angle rows (θ1..θ5); base rows must vanish.
      Vec5 Q;
      const double fx = f[dof("root_x")], fz = f[dof("root_z")];
      EXPECT_NEAR(fx, 0.0, kMapTol);
      EXPECT_NEAR(fz, 0.0, kMapTol);
      const double fs_hip = f[dof(std::string(sp) + "hip")], fs_knee = f[dof(std::string(sp) + "knee")];
      const double fw_hip = f[dof(std::string(wp) + "hip")], fw_knee = f[dof(std::string(wp) + "knee")];
      const double fpitch = f[dof("root_pitch")];
      double fs_ankle = 0.0;
      if (plant.hasAnkles()) {
        fs_ankle = f[dof(std::string(sp) + "ankle")];
        EXPECT_NEAR(f[dof(std::string(wp) + "ankle")], 0.0, kMapTol);
      }
      Q(0) = fs_knee - fs_ankle;        // θ1: s_knee = θ1 − θ2, a_s = ψ − θ1
      Q(1) = fs_hip - fs_knee;          // θ2: s_hip = θ2 − θ3
      Q(2) = fpitch - fs_hip - fw_hip;  // θ3
      Q(3) = fw_hip - fw_knee;          // θ4: w_hip = θ4 − θ3 − π
      Q(4) = fw_knee;                   // θ5: w_knee = θ5 − θ4
      EXPECT_LT((Q - S.col(j)).norm(), kMapTol) << name << " joint " << j;
    }
  }
  // Underactuated plant: a stance-ankle torque is an error, not silently dropped.
  if (!plant.hasAnkles()) {
    EXPECT_THROW(plant.setJointTorques(Leg::kLeft, Vec5(1.0, 0, 0, 0, 0)), std::invalid_argument);
  }
  EXPECT_THROW(plant.setJointTorques(Leg::kLeft, Vec5(0, NAN, 0, 0, 0)), std::invalid_argument);
  expectNoWarnings(plant);
}

INSTANTIATE_TEST_SUITE_P(Models, StateMapTest, ::testing::Values("dehghani", "muwu2004", "rabbit"));

}  // namespace
}  // namespace fivelink::testing
